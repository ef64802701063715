#include "ommgps/io/match_output.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <variant>

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/atomic_output.hpp"
#include "ommgps/io/csv_text.hpp"
#include "ommgps/io/decimal_text.hpp"

namespace ommgps::io {
namespace {

using engine::EpochSolution;

FieldValue real(double v) {
  return std::isfinite(v) ? FieldValue(v) : FieldValue();
}
FieldValue real(const std::optional<double>& v) {
  return v ? real(*v) : FieldValue();
}
FieldValue integer(long v) {
  return FieldValue(static_cast<std::int64_t>(v));
}
FieldValue text(std::string_view s) {
  return FieldValue(std::string(s));
}
// The ISO text of t. The rows of one epoch (positions, raw_fixes, its post-processed
// anchor) ask for the same time in turn, so the last one formatted is kept.
const std::string& isoString(const GpsTime& t) {
  thread_local std::optional<GpsTime> last;
  thread_local std::string iso;
  if (last != t) {
    iso = t.iso();
    last = t;
  }
  return iso;
}
FieldValue isoText(const GpsTime& t) {
  return FieldValue(isoString(t));
}
FieldValue count(int n) {  // -1: unknown
  return n >= 0 ? integer(n) : FieldValue();
}
FieldValue check(const matching::CriterionCheck& c) {
  return c.evaluated ? real(c.value) : FieldValue();
}

const std::vector<EpochColumn> kPositionColumns = {
    {"time", FieldType::kTime, [](const EpochSolution& e) { return isoText(e.time); }},
    {"x", FieldType::kReal,
     [](const EpochSolution& e) {
       return e.position ? real(e.position->point.x()) : FieldValue();
     }},
    {"y", FieldType::kReal,
     [](const EpochSolution& e) {
       return e.position ? real(e.position->point.y()) : FieldValue();
     }},
    {"z", FieldType::kReal, [](const EpochSolution& e) { return real(e.height_m); }},
    {"chainage", FieldType::kReal,
     [](const EpochSolution& e) { return e.position ? real(e.position->s2) : FieldValue(); }},
    {"chainage_3d", FieldType::kReal,
     [](const EpochSolution& e) { return e.position ? real(e.position->s3) : FieldValue(); }},
    {"source", FieldType::kString,
     [](const EpochSolution& e) { return text(engine::sourceName(e.source)); }},
    {"accepted", FieldType::kInteger, [](const EpochSolution& e) { return integer(e.accepted); },
     true},
    {"reject_reason", FieldType::kString,
     [](const EpochSolution& e) {
       return e.accepted ? FieldValue() : text(matching::reasonName(e.reject));
     },
     true},
    {"no_raw_reason", FieldType::kString,
     [](const EpochSolution& e) {
       return e.no_raw_reason.empty() ? FieldValue() : text(e.no_raw_reason);
     }},
    {"raw_x", FieldType::kReal,
     [](const EpochSolution& e) { return e.raw ? real(e.raw->en.x()) : FieldValue(); }},
    {"raw_y", FieldType::kReal,
     [](const EpochSolution& e) { return e.raw ? real(e.raw->en.y()) : FieldValue(); }},
    {"raw_h", FieldType::kReal,
     [](const EpochSolution& e) { return e.raw ? real(e.raw->h_ellipsoidal) : FieldValue(); }},
    {"raw_distance_m", FieldType::kReal,
     [](const EpochSolution& e) {
       return e.raw ? real(e.raw->centreline_distance_m) : FieldValue();
     }},
    {"distance_error_m", FieldType::kReal,
     [](const EpochSolution& e) { return check(e.criteria.distance_error); }, true},
    {"bearing_error_deg", FieldType::kReal,
     [](const EpochSolution& e) {
       const auto& c = e.criteria.bearing_error;
       return c.evaluated ? real(c.value * 180.0 / 3.14159265358979323846) : FieldValue();
     },
     true},
    {"cdop_residual_m", FieldType::kReal,
     [](const EpochSolution& e) { return check(e.criteria.cdop_residual); }, true},
    {"centreline_distance_m", FieldType::kReal,
     [](const EpochSolution& e) { return check(e.criteria.centreline_distance); }, true},
    {"nsat_change", FieldType::kReal,
     [](const EpochSolution& e) { return check(e.criteria.satellite_count); }, true},
    {"odometer_step_error_m", FieldType::kReal,
     [](const EpochSolution& e) { return check(e.criteria.odometer_step); }, true},
    {"cdop", FieldType::kReal, [](const EpochSolution& e) { return real(e.cdop); }, true},
    {"nsat", FieldType::kInteger,
     [](const EpochSolution& e) {
       return e.raw && e.raw->nsat >= 0 ? integer(e.raw->nsat) : FieldValue();
     }},
    {"pdop", FieldType::kReal,
     [](const EpochSolution& e) { return e.raw ? real(e.raw->pdop) : FieldValue(); }},
    {"height_aided", FieldType::kInteger,
     [](const EpochSolution& e) { return e.raw ? integer(e.raw->height_aided) : FieldValue(); }},
    {"cor_corrected", FieldType::kInteger,
     [](const EpochSolution& e) { return e.cor ? integer(e.cor_corrected) : FieldValue(); }, true},
    {"longtrack_shift_m", FieldType::kReal,
     [](const EpochSolution& e) { return e.accepted ? real(e.longtrack_shift_m) : FieldValue(); },
     true},
    {"odometer_step_m", FieldType::kReal, [](const EpochSolution& e) { return real(e.dd_m); }},
    {"gps_step_m", FieldType::kReal, [](const EpochSolution& e) { return real(e.dD_m); }, true},
    {"factor", FieldType::kReal, [](const EpochSolution& e) { return real(e.calibration.factor); },
     true},
    {"C", FieldType::kReal, [](const EpochSolution& e) { return real(e.calibration.c_global); },
     true},
    {"Ct", FieldType::kReal, [](const EpochSolution& e) { return real(e.calibration.ct); }, true},
    {"C0", FieldType::kReal, [](const EpochSolution& e) { return real(e.calibration.c0); }, true},
    {"branch", FieldType::kString,
     [](const EpochSolution& e) { return text(odometer::branchName(e.calibration.branch)); }, true},
    {"sigma_along_m", FieldType::kReal,
     [](const EpochSolution& e) { return real(e.estimate.sigma_along_m); }},
    {"bound95_m", FieldType::kReal,
     [](const EpochSolution& e) { return real(e.estimate.bound95_m); }},
    {"speed_mps", FieldType::kReal,
     [](const EpochSolution& e) { return real(e.estimate.speed_mps); }},
    {"odo_scale", FieldType::kReal,
     [](const EpochSolution& e) { return real(e.estimate.odo_scale); }},
    {"clock_bias_m", FieldType::kReal,
     [](const EpochSolution& e) { return real(e.estimate.clock_bias_m); }},
    {"nsat_used", FieldType::kInteger,
     [](const EpochSolution& e) { return count(e.estimate.nsat_used); }},
};

const std::vector<EpochColumn> kRawColumns = {
    {"time", FieldType::kTime, [](const EpochSolution& e) { return isoText(e.time); }},
    {"x", FieldType::kReal, [](const EpochSolution& e) { return real(e.raw->en.x()); }},
    {"y", FieldType::kReal, [](const EpochSolution& e) { return real(e.raw->en.y()); }},
    {"h", FieldType::kReal, [](const EpochSolution& e) { return real(e.raw->h_ellipsoidal); }},
    {"nsat", FieldType::kInteger,
     [](const EpochSolution& e) { return e.raw->nsat >= 0 ? integer(e.raw->nsat) : FieldValue(); }},
    {"pdop", FieldType::kReal, [](const EpochSolution& e) { return real(e.raw->pdop); }},
    {"hdop", FieldType::kReal, [](const EpochSolution& e) { return real(e.raw->hdop); }},
    {"height_aided", FieldType::kInteger,
     [](const EpochSolution& e) { return integer(e.raw->height_aided); }},
    {"centreline_distance_m", FieldType::kReal,
     [](const EpochSolution& e) { return real(e.raw->centreline_distance_m); }},
    {"within_gate", FieldType::kInteger,
     [](const EpochSolution& e) { return integer(e.raw->within_gate); }},
    {"accepted", FieldType::kInteger, [](const EpochSolution& e) { return integer(e.accepted); },
     true},
    {"reject_reason", FieldType::kString,
     [](const EpochSolution& e) {
       return e.accepted ? FieldValue() : text(matching::reasonName(e.reject));
     },
     true},
    {"estimated_error_m", FieldType::kReal,
     [](const EpochSolution& e) { return real(e.raw->estimated_error_m); }},
};

// The estimator's own accuracy, in the positions and postprocessed tables alike.
const std::vector<FieldDef> kEstimateFields = {
    {"sigma_along_m", FieldType::kReal}, {"bound95_m", FieldType::kReal},
    {"speed_mps", FieldType::kReal},     {"odo_scale", FieldType::kReal},
    {"clock_bias_m", FieldType::kReal},  {"nsat_used", FieldType::kInteger}};

const std::vector<FieldDef> kPostprocessedFields = [] {
  std::vector<FieldDef> f = {{"time", FieldType::kTime},     {"x", FieldType::kReal},
                             {"y", FieldType::kReal},        {"z", FieldType::kReal},
                             {"chainage", FieldType::kReal}, {"chainage_3d", FieldType::kReal},
                             {"source", FieldType::kString}};
  f.insert(f.end(), kEstimateFields.begin(), kEstimateFields.end());
  return f;
}();

const std::vector<FieldDef> kSatelliteFields = {
    {"time", FieldType::kTime},          {"sat", FieldType::kString},
    {"elevation_deg", FieldType::kReal}, {"azimuth_deg", FieldType::kReal},
    {"residual_m", FieldType::kReal},    {"weight", FieldType::kReal},
    {"used", FieldType::kInteger}};

const std::vector<FieldDef> kBeaconFields = {
    {"id", FieldType::kString},        {"time", FieldType::kTime},
    {"x", FieldType::kReal},           {"y", FieldType::kReal},
    {"chainage", FieldType::kReal},    {"est_x", FieldType::kReal},
    {"est_y", FieldType::kReal},       {"error_m", FieldType::kReal},
    {"along_m", FieldType::kReal},     {"cross_m", FieldType::kReal},
    {"source", FieldType::kString},    {"gps_error_m", FieldType::kReal},
    {"gps_method", FieldType::kString}};

// A table as CSV text, written through a temporary file. Rows are formatted into one
// buffer and written in large blocks: an ostream insertion per value costs more than the
// formatting itself.
class CsvTableOutput {
 public:
  CsvTableOutput(const std::filesystem::path& path, const std::vector<FieldDef>& fields)
      : output_(path), out_(output_.tempPath()) {
    if (!out_) throw InputError(path.string(), "cannot create the output file");
    for (size_t i = 0; i < fields.size(); ++i) {
      if (i) buf_ += ',';
      buf_ += fields[i].name;
    }
    buf_ += '\n';
  }
  void row(const std::vector<FieldValue>& values) {
    for (size_t i = 0; i < values.size(); ++i) {
      if (i) buf_ += ',';
      std::visit([this](const auto& v) { append(v); }, values[i]);
    }
    buf_ += '\n';
    if (buf_.size() >= kBlockBytes) flush();
  }
  void commit() {
    flush();
    out_.close();
    if (!out_) throw InputError(output_.finalPath().string(), "writing the output failed");
    output_.commit();
  }

 private:
  static constexpr size_t kBlockBytes = 1 << 16;

  void append(std::monostate) {}  // NULL: an empty field
  void append(double d) {
    char text[32];  // as printf's %.10g, without its cost per value
    buf_.append(text, writeDecimal10(text, text + sizeof text, d));
  }
  void append(std::int64_t n) {
    char text[24];
    buf_.append(text, std::to_chars(text, text + sizeof text, n).ptr);
  }
  void append(const std::string& s) { appendCsvField(buf_, s); }
  void flush() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

  AtomicOutput output_;
  std::ofstream out_;
  std::string buf_;
};

enum Table { kPositions, kRaw, kPostprocessed, kBeacons, kSatellites, kTables };
// The layer names; a CSV output writes each table but the positions beside it as
// <stem>-<name>.csv.
constexpr const char* kTableNames[kTables] = {"positions", "raw_fixes", "postprocessed", "beacons",
                                              "satellites"};

std::filesystem::path csvTablePath(const std::filesystem::path& positions, Table t) {
  if (t == kPositions) return positions;
  auto p = positions;
  return p.replace_filename(positions.stem().string() + "-" + kTableNames[t] + ".csv");
}

const std::vector<FieldDef>& positionFields() {
  static const std::vector<FieldDef> fields = fieldsOf(kPositionColumns);
  return fields;
}
const std::vector<FieldDef>& rawFixFields() {
  static const std::vector<FieldDef> fields = fieldsOf(kRawColumns);
  return fields;
}

const std::vector<FieldDef>& tableFields(Table t) {
  static const std::vector<FieldDef>* fields[kTables] = {
      &positionFields(), &rawFixFields(), &kPostprocessedFields, &kBeaconFields, &kSatelliteFields};
  return *fields[t];
}

}  // namespace

const std::vector<EpochColumn>& positionColumns() {
  return kPositionColumns;
}
const std::vector<EpochColumn>& rawFixColumns() {
  return kRawColumns;
}

std::vector<FieldDef> fieldsOf(const std::vector<EpochColumn>& columns) {
  std::vector<FieldDef> f;
  for (const auto& c : columns) f.push_back({c.name, c.type});
  return f;
}

void fillRow(const std::vector<EpochColumn>& columns, const EpochSolution& e,
             std::vector<FieldValue>& row) {
  row.resize(columns.size());
  const bool tight = e.estimator == engine::EstimatorKind::tight;
  for (size_t i = 0; i < columns.size(); ++i) {
    row[i] = tight && columns[i].paper_only ? FieldValue() : columns[i].value(e);
  }
}

std::vector<FieldValue> rowOf(const std::vector<EpochColumn>& columns, const EpochSolution& e) {
  std::vector<FieldValue> row;
  fillRow(columns, e, row);
  return row;
}
const std::vector<FieldDef>& postprocessedFields() {
  return kPostprocessedFields;
}
const std::vector<FieldDef>& beaconFields() {
  return kBeaconFields;
}

const std::vector<FieldDef>& satelliteFields() {
  return kSatelliteFields;
}

std::vector<FieldValue> postprocessedRow(const engine::SmoothedEpoch& e, std::optional<double> z) {
  const auto& p = e.position;
  const auto& a = e.estimate;
  return {isoText(e.time),
          real(p.point.x()),
          real(p.point.y()),
          real(z),
          real(p.s2),
          real(p.s3),
          text(engine::sourceName(e.source)),
          real(a.sigma_along_m),
          real(a.bound95_m),
          real(a.speed_mps),
          real(a.odo_scale),
          real(a.clock_bias_m),
          count(a.nsat_used)};
}

namespace {

// satelliteRow into `row`, whose storage, and that of its time text, is reused: the table
// has a row for every satellite of every epoch.
void fillSatelliteRow(const GpsTime& t, const engine::SatelliteResidual& s,
                      std::vector<FieldValue>& row) {
  row.resize(7);
  row[0] = isoString(t);
  row[1] = s.sat.str();
  row[2] = real(s.elevation_deg);
  row[3] = real(s.azimuth_deg);
  row[4] = real(s.residual_m);
  row[5] = real(s.weight);
  row[6] = integer(s.used);
}

}  // namespace

std::vector<FieldValue> satelliteRow(const GpsTime& t, const engine::SatelliteResidual& s) {
  std::vector<FieldValue> row;
  fillSatelliteRow(t, s, row);
  return row;
}

std::vector<FieldValue> beaconRow(const evaluation::BeaconError& b,
                                  const evaluation::Beacon& truth) {
  static const char* kSource[] = {"gps", "odometer", "mixed"};
  static const char* kGpsMethod[] = {"none", "interpolated", "nearest"};
  return {text(b.id),
          isoText(b.t),
          real(truth.truth.x()),
          real(truth.truth.y()),
          real(truth.chainage_m),
          b.estimate ? real(b.estimate->x()) : FieldValue(),
          b.estimate ? real(b.estimate->y()) : FieldValue(),
          real(b.error_m),
          real(b.along_m),
          real(b.cross_m),
          b.estimate ? text(kSource[static_cast<int>(b.source)]) : FieldValue(),
          real(b.gps_error_m),
          text(kGpsMethod[static_cast<int>(b.gps_method)])};
}

struct MatchOutput::Impl {
  std::unique_ptr<VectorWriter> gpkg;
  LayerSink* layers_sink = nullptr;  // the GeoPackage, or the caller's sink
  int layers[kTables] = {-1, -1, -1, -1, -1};
  std::unique_ptr<CsvTableOutput> csv[kTables];
  std::vector<FieldValue> epoch_row;      // kept across epochs, so its storage is reused
  std::vector<FieldValue> satellite_row;  // likewise

  void addLayers(LayerSink& sink) {
    layers_sink = &sink;
    const auto add = [&](Table t, GeometryType g, const std::vector<FieldDef>& fields) {
      layers[t] = sink.addLayer(kTableNames[t], g, fields);
    };
    add(kPositions, GeometryType::kPoint25D, positionFields());
    add(kRaw, GeometryType::kPoint25D, rawFixFields());
    add(kPostprocessed, GeometryType::kPoint25D, kPostprocessedFields);
    add(kBeacons, GeometryType::kPoint, kBeaconFields);
    add(kSatellites, GeometryType::kNone, kSatelliteFields);
  }

  // xyz absent: a feature with a NULL geometry (a CSV row has no geometry).
  void row(Table t, const std::optional<Vec3>& xyz, const std::vector<FieldValue>& values) {
    if (layers_sink) {
      return xyz ? layers_sink->addPoint(layers[t], *xyz, values)
                 : layers_sink->addRecord(layers[t], values);
    }
    csv[t]->row(values);
  }
};

MatchOutput::MatchOutput(const std::string& path, const std::string& crs)
    : impl_(std::make_unique<Impl>()) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".gpkg") {
    impl_->gpkg = std::make_unique<VectorWriter>(path, crs);
    impl_->addLayers(*impl_->gpkg);
  } else if (ext == ".csv") {
    // Every table, if only its header: a table of an earlier run to the same name is
    // replaced, never left beside this run's others.
    for (int t = 0; t < kTables; ++t) {
      const auto table = static_cast<Table>(t);
      impl_->csv[t] =
          std::make_unique<CsvTableOutput>(csvTablePath(path, table), tableFields(table));
    }
  } else {
    throw InputError(path, "unknown output format: expected a .gpkg or .csv file name");
  }
}

MatchOutput::MatchOutput(LayerSink& sink) : impl_(std::make_unique<Impl>()) {
  impl_->addLayers(sink);
}

MatchOutput::~MatchOutput() = default;

std::vector<std::string> MatchOutput::files(const std::string& path) {
  if (std::filesystem::path(path).extension() != ".csv") return {path};
  std::vector<std::string> out;
  for (int t = 0; t < kTables; ++t)
    out.push_back(csvTablePath(path, static_cast<Table>(t)).string());
  return out;
}

void MatchOutput::add(const EpochSolution& e) {
  std::optional<Vec3> at;  // one feature per epoch: without a position, no geometry
  if (e.position) {
    at = Vec3(e.position->point.x(), e.position->point.y(), e.height_m.value_or(0.0));
  }
  fillRow(kPositionColumns, e, impl_->epoch_row);
  impl_->row(kPositions, at, impl_->epoch_row);
  for (const auto& s : e.satellites) {
    fillSatelliteRow(e.time, s, impl_->satellite_row);
    impl_->row(kSatellites, std::nullopt, impl_->satellite_row);
  }
}

void MatchOutput::addRawFix(const EpochSolution& e) {
  const Vec3 raw(e.raw->en.x(), e.raw->en.y(), e.raw->h_ellipsoidal);
  fillRow(kRawColumns, e, impl_->epoch_row);
  impl_->row(kRaw, raw, impl_->epoch_row);
}

void MatchOutput::addPostprocessed(const engine::SmoothedEpoch& e, std::optional<double> z) {
  const auto& p = e.position;
  const Vec3 xyz(p.point.x(), p.point.y(), z.value_or(0.0));
  impl_->row(kPostprocessed, xyz, postprocessedRow(e, z));
}

void MatchOutput::addBeacons(const evaluation::BeaconReport& report,
                             const std::vector<evaluation::Beacon>& beacons) {
  for (size_t i = 0; i < report.beacons.size() && i < beacons.size(); ++i) {
    const Vec3 xyz(beacons[i].truth.x(), beacons[i].truth.y(), 0.0);
    impl_->row(kBeacons, xyz, beaconRow(report.beacons[i], beacons[i]));
  }
}

void MatchOutput::commit() {
  if (impl_->gpkg) return impl_->gpkg->commit();
  if (impl_->layers_sink) return;  // the caller's sink has every row already
  for (auto& t : impl_->csv) t->commit();
}

}  // namespace ommgps::io
