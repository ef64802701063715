#include "ommgps/gnss/rinex_observation_reader.hpp"

#include <array>
#include <cstring>

#include "ommgps/core/input_error.hpp"
#include "ommgps/gnss/hatanaka_line_source.hpp"
#include "ommgps/gnss/line_source.hpp"
#include "ommgps/gnss/rinex_observation_codes.hpp"
#include "rinex_text.hpp"

namespace ommgps::gnss {
namespace {

using rinex::column;

constexpr System kAllSystems[] = {System::Gps,  System::Glonass, System::Galileo, System::Beidou,
                                  System::Qzss, System::Sbas,    System::Navic};
constexpr size_t kSystemCount = std::size(kAllSystems);
constexpr size_t kFieldWidth = 16;  // F14.3 value, LLI, SSI
constexpr int kRinex2ObsPerLine = 5;
constexpr int kRinex2SatsPerLine = 12;

size_t systemIndex(System sys) {
  for (size_t i = 0; i < kSystemCount; ++i)
    if (kAllSystems[i] == sys) return i;
  return 0;
}

// One observation column of a system: its RINEX 3 code, or none (column ignored). Values
// under a code the header already reported as unknown are dropped without a further count.
struct Column {
  char code[4] = {0, 0, 0, 0};
  bool unknown_code = false;
  bool mapped() const { return code[0] != 0; }
};

struct TypeListLayout {
  const char* label;
  int per_line;
  size_t first, step, width;
};

struct EpochHead {
  GpsTime time;
  bool has_time = false;
  int flag = 0;
  int count = 0;  // satellites, or special records for flags 2-5
  double clock = 0.0;
  std::vector<std::string> rinex2_sats;  // RINEX 2 lists the satellites in the epoch line
};

bool parseSatId(std::string_view text, SatId& sat) {
  if (text.size() < 3) return false;
  System sys;
  if (!systemFromLetter(text[0], sys)) return false;
  int prn = 0;
  if (!rinex::parseInt(text.substr(1, 2), prn) || prn < 1) return false;
  sat.system = sys;
  sat.prn = prn;
  return true;
}

}  // namespace

struct RinexObservationReader::Impl {
  std::string path;
  std::unique_ptr<LineSource> lines;
  RinexObservationHeader header;
  DefectTally defects;
  std::array<std::vector<Column>, kSystemCount> columns;
  long epochs = 0;
  long events = 0;
  std::optional<GpsTime> last_time;
  std::optional<CalendarTime> first_obs;  // converted once the time system is known
  bool types_seen = false;
  std::string line;  // reused buffer

  bool rinex3() const { return header.version >= 3.0; }
  long lineNo() const { return lines->lineNumber(); }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(path, lineNo(), problem);
  }

  void open();
  void readVersionLine();
  void readHeader();
  void applyHeaderLine(std::string_view label);
  std::vector<std::string> readTypeList(const TypeListLayout& layout, int count);
  void readRinex2Types();
  void readRinex3Types();
  void readGlonassSlots();
  void readFirstObs();
  void finishHeader();
  void buildColumns();
  Vec3 threeReals(const char* what) const;

  bool nextLine() { return lines->next(line); }
  void requireLine(const char* what) {
    if (!nextLine())
      throw InputError(path, lineNo() + 1, std::string("file ends early: expected ") + what);
  }
  bool next(ObservationEpoch& epoch);
  EpochHead parseEpochLine();
  void parseEpochTime(EpochHead& head, int year, size_t month_at, size_t sec_at);
  void readRinex2SatList(EpochHead& head);
  void readSpecialRecords(int count);
  void readSatellites(const EpochHead& head, ObservationEpoch& epoch);
  void readRinex2Satellite(const std::string& id, SatObservation& out);
  void readRinex3Satellite(SatObservation& out, bool& keep);
  void readFields(std::string_view text, size_t first_field, size_t count,
                  const std::vector<Column>& cols, SatObservation& out);
  void addSignal(std::string_view field, const Column& col, SatObservation& out);
  bool isDuplicate(const ObservationEpoch& epoch, size_t filled, const SatId& sat);
};

void RinexObservationReader::Impl::open() {
  lines = openTextLines(path);
  if (!nextLine()) throw InputError(path, 1, "empty file: expected a RINEX VERSION / TYPE record");
  if (isCompactRinexFirstLine(line)) {
    double crx = 0.0;
    rinex::parseReal(column(line, 0, 9), crx);
    header.compact_version = crx;
    lines->unread(line);
    lines = expandCompactRinex(std::move(lines));
    if (!nextLine()) fail("file ends before the RINEX VERSION / TYPE record");
  }
  readVersionLine();
  readHeader();
}

void RinexObservationReader::Impl::readVersionLine() {
  header.version = rinex::rinexVersion(line, path, lineNo());
  const char type = column(line, 20, 1).empty() ? ' ' : line[20];
  if (type != 'O')
    fail(std::string("expected an observation file ('O' in column 21), found '") + type + "'");
  const char sys = column(line, 40, 1).empty() ? ' ' : line[40];
  header.file_system = sys == ' ' ? 'G' : sys;  // RINEX 2: blank means GPS
  System ignored;
  if (header.file_system != 'M' && !systemFromLetter(header.file_system, ignored))
    fail(std::string("unknown satellite system '") + sys + "' in column 41");
}

void RinexObservationReader::Impl::readHeader() {
  while (true) {
    if (!nextLine()) throw InputError(path, lineNo() + 1, "file ends before END OF HEADER");
    const std::string_view label = rinex::headerLabel(line);
    if (label == "END OF HEADER") break;
    applyHeaderLine(label);
  }
  finishHeader();
}

Vec3 RinexObservationReader::Impl::threeReals(const char* what) const {
  Vec3 v;
  for (int i = 0; i < 3; ++i)
    if (!rinex::parseReal(column(line, 14 * i, 14), v[i]))
      fail(std::string("expected three numbers (3F14.4) in ") + what);
  return v;
}

void RinexObservationReader::Impl::applyHeaderLine(std::string_view label) {
  auto text = [&](size_t start, size_t width) {
    return std::string(rinex::trim(column(line, start, width)));
  };
  if (label == "MARKER NAME") {
    header.marker_name = text(0, 60);
  } else if (label == "MARKER NUMBER") {
    header.marker_number = text(0, 20);
  } else if (label == "REC # / TYPE / VERS") {
    header.receiver_type = text(20, 20);
  } else if (label == "ANT # / TYPE") {
    header.antenna_type = text(20, 20);
  } else if (label == "APPROX POSITION XYZ") {
    const Vec3 xyz = threeReals("APPROX POSITION XYZ");
    header.approx_position = xyz.isZero() ? std::nullopt : std::optional<Vec3>(xyz);  // 0: unknown
  } else if (label == "ANTENNA: DELTA H/E/N") {
    header.antenna_delta_hen = threeReals("ANTENNA: DELTA H/E/N");
  } else if (label == "INTERVAL") {
    if (!rinex::parseReal(column(line, 0, 10), header.interval))
      fail("expected the interval in seconds (F10.3) in columns 1-10");
  } else if (label == "LEAP SECONDS") {
    int leap = 0;
    if (!rinex::parseInt(column(line, 0, 6), leap))
      fail("expected the leap seconds (I6) in columns 1-6");
    header.leap_seconds = leap;
  } else if (label == "SIGNAL STRENGTH UNIT") {
    header.signal_strength_unit = text(0, 20);
  } else if (label == "# / TYPES OF OBSERV" && !rinex3()) {
    readRinex2Types();
  } else if (label == "SYS / # / OBS TYPES" && rinex3()) {
    readRinex3Types();
  } else if (label == "GLONASS SLOT / FRQ #") {
    readGlonassSlots();
  } else if (label == "TIME OF FIRST OBS") {
    readFirstObs();
  }
}

// The codes of a type-list record and its continuation lines: `per_line` codes of `width`
// characters each, the first at column `first` (0-based) and then every `step` columns.
std::vector<std::string> RinexObservationReader::Impl::readTypeList(const TypeListLayout& l,
                                                                    int count) {
  std::vector<std::string> codes;
  const std::string continuation = std::string("a continuation line of ") + l.label;
  for (int i = 0; i < count; ++i) {
    if (i > 0 && i % l.per_line == 0) {
      requireLine(continuation.c_str());
      if (rinex::headerLabel(line) != l.label || line[0] != ' ') fail("expected " + continuation);
    }
    std::string code(rinex::trim(column(line, l.first + l.step * (i % l.per_line), l.width)));
    if (code.empty())
      fail("expected " + std::to_string(count) + " observation types, found " + std::to_string(i));
    codes.push_back(std::move(code));
  }
  return codes;
}

void RinexObservationReader::Impl::readRinex2Types() {
  int count = 0;
  if (!rinex::parseInt(column(line, 0, 6), count) || count < 1)
    fail("expected the number of observation types (I6) in columns 1-6");
  header.rinex2_obs_types = readTypeList({"# / TYPES OF OBSERV", 9, 10, 6, 2}, count);
  for (const std::string& name : header.rinex2_obs_types)
    if (!isKnownRinex2Name(name)) defects.add(rinex_defect::kUnknownObservationCode, lineNo());
  types_seen = true;
  buildColumns();
}

void RinexObservationReader::Impl::readRinex3Types() {
  System sys;
  int count = 0;
  if (line[0] == ' ' || !systemFromLetter(line[0], sys))
    fail("expected a satellite system letter in column 1 of SYS / # / OBS TYPES");
  if (!rinex::parseInt(column(line, 3, 3), count) || count < 1)
    fail("expected the number of observation types (I3) in columns 4-6");
  std::vector<std::string>& codes = header.obs_types[sys];
  codes = readTypeList({"SYS / # / OBS TYPES", 13, 7, 4, 3}, count);
  std::vector<Column>& cols = columns[systemIndex(sys)];
  cols.assign(codes.size(), Column{});
  for (size_t i = 0; i < codes.size(); ++i) {
    codes[i] = currentRinex3Code(std::move(codes[i]), sys, header.version);
    cols[i].unknown_code = !isRinex3Code(codes[i]);
    if (cols[i].unknown_code)
      defects.add(rinex_defect::kUnknownObservationCode, lineNo());
    else
      std::memcpy(cols[i].code, codes[i].data(), 3);
  }
  types_seen = true;
}

void RinexObservationReader::Impl::readGlonassSlots() {
  constexpr int kPerLine = 8;
  for (int i = 0; i < kPerLine; ++i) {
    const std::string_view sat = column(line, 4 + 7 * i, 3);
    if (rinex::isBlank(sat)) break;
    SatId id;
    int k = 0;
    if (!parseSatId(sat, id) || id.system != System::Glonass ||
        !rinex::parseInt(column(line, 8 + 7 * i, 2), k))
      fail("expected GLONASS slot and frequency pairs (A3, 1X, I2) in GLONASS SLOT / FRQ #");
    header.glonass_frequency[id.prn] = k;
  }
}

void RinexObservationReader::Impl::readFirstObs() {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0;
  double second = 0;
  if (!rinex::parseInt(column(line, 0, 6), year) || !rinex::parseInt(column(line, 6, 6), month) ||
      !rinex::parseInt(column(line, 12, 6), day) || !rinex::parseInt(column(line, 18, 6), hour) ||
      !rinex::parseInt(column(line, 24, 6), minute) ||
      !rinex::parseReal(column(line, 30, 13), second))
    fail("expected the time of first observation (5I6, F13.7) in columns 1-43");
  const std::string sys(rinex::trim(column(line, 48, 3)));
  if (!sys.empty() && !rinex::isKnownTimeSystem(sys))
    fail("unknown time system '" + sys +
         "' in columns 49-51: expected GPS, GLO, GAL, BDT, "
         "QZS or IRN");
  if (!sys.empty()) header.time_system = sys;
  first_obs = CalendarTime{year, month, day, hour, minute, second};
}

void RinexObservationReader::Impl::finishHeader() {
  if (!types_seen)
    fail(rinex3() ? "no SYS / # / OBS TYPES record before END OF HEADER"
                  : "no # / TYPES OF OBSERV record before END OF HEADER");
  if (header.time_system.empty()) header.time_system = rinex::defaultTimeSystem(header.file_system);
  if (first_obs) header.first_obs = rinex::toGpsTime(*first_obs, header.time_system);
}

void RinexObservationReader::Impl::buildColumns() {
  const std::string systems =
      header.file_system == 'M' ? "GRECJS" : std::string(1, header.file_system);
  header.obs_types.clear();
  for (System sys : kAllSystems) {
    std::vector<Column>& cols = columns[systemIndex(sys)];
    cols.assign(header.rinex2_obs_types.size(), Column{});
    const bool listed = systems.find(static_cast<char>(sys)) != std::string::npos;
    for (size_t i = 0; i < cols.size(); ++i) {
      cols[i].unknown_code = !isKnownRinex2Name(header.rinex2_obs_types[i]);
      const std::string code = rinex3CodeFromRinex2(header.rinex2_obs_types[i], sys);
      if (code.empty()) continue;
      std::memcpy(cols[i].code, code.data(), 3);
      if (listed) header.obs_types[sys].push_back(code);
    }
  }
}

// ---------------------------------------------------------------------------- data records

bool RinexObservationReader::Impl::next(ObservationEpoch& epoch) {
  while (true) {
    if (!nextLine()) return false;
    if (rinex::isBlank(line)) continue;  // blank lines between or after records carry nothing
    const long epoch_line = lineNo();
    EpochHead head = parseEpochLine();
    if (head.flag >= 2 && head.flag <= 5) {
      readSpecialRecords(head.count);
      continue;
    }
    if (!head.has_time) fail("expected the epoch date and time of an observation epoch");
    epoch.time = head.time;
    epoch.flag = head.flag;
    epoch.receiver_clock_offset = head.clock;
    readSatellites(head, epoch);
    if (last_time && epoch.time <= *last_time)
      defects.add(rinex_defect::kEpochOutOfOrder, epoch_line);
    last_time = epoch.time;
    ++epochs;
    return true;
  }
}

EpochHead RinexObservationReader::Impl::parseEpochLine() {
  EpochHead head;
  const size_t flag_at = rinex3() ? 31 : 28;
  const char* layout = rinex3() ? "'> yyyy mm dd hh mm ss.sssssss  f nnn' (RINEX 3)"
                                : "' yy mm dd hh mm ss.sssssss  f nnn' (RINEX 2)";
  if (line[0] != (rinex3() ? '>' : ' ') || !rinex::parseInt(column(line, flag_at, 1), head.flag) ||
      head.flag > 6 || !rinex::parseInt(column(line, flag_at + 1, 3), head.count) || head.count < 0)
    fail(std::string("expected an epoch line ") + layout);
  const std::string_view date = rinex3() ? column(line, 2, 27) : column(line, 1, 25);
  if (!rinex::isBlank(date)) {  // flags 2-5 may leave the date blank
    int year = 0;
    if (!rinex::parseInt(rinex3() ? column(line, 2, 4) : column(line, 1, 2), year))
      fail(std::string("expected the year of an epoch line ") + layout);
    if (rinex3())
      parseEpochTime(head, year, 7, 18);
    else
      parseEpochTime(head, rinex::fullYear(year), 4, 15);
  }
  const std::string_view clock = rinex3() ? column(line, 41, 15) : column(line, 68, 12);
  if (!rinex::isBlank(clock) && !rinex::parseReal(clock, head.clock))
    fail("expected the receiver clock offset in seconds in the epoch line");
  if (!rinex3() && !(head.flag >= 2 && head.flag <= 5)) readRinex2SatList(head);
  return head;
}

void RinexObservationReader::Impl::parseEpochTime(EpochHead& head, int year, size_t month_at,
                                                  size_t sec_at) {
  int month = 0, day = 0, hour = 0, minute = 0;
  double second = 0.0;
  const bool ok = rinex::parseInt(column(line, month_at, 2), month) &&
                  rinex::parseInt(column(line, month_at + 3, 2), day) &&
                  rinex::parseInt(column(line, month_at + 6, 2), hour) &&
                  rinex::parseInt(column(line, month_at + 9, 2), minute) &&
                  rinex::parseReal(column(line, sec_at, 11), second);
  if (!ok || month < 1 || month > 12 || day < 1 || day > 31 || hour < 0 || hour > 23 ||
      minute < 0 || minute > 59 || second < 0.0 || second >= 61.0)
    fail("expected a valid epoch date and time (month, day, hour, minute, seconds F11.7)");
  head.time = rinex::toGpsTime({year, month, day, hour, minute, second}, header.time_system);
  head.has_time = true;
}

void RinexObservationReader::Impl::readRinex2SatList(EpochHead& head) {
  head.rinex2_sats.clear();
  for (int i = 0; i < head.count; ++i) {
    if (i > 0 && i % kRinex2SatsPerLine == 0) {
      requireLine("a continuation line of the epoch's satellite list");
      if (!rinex::isBlank(column(line, 0, 32)))
        fail("expected a continuation line of the satellite list (columns 1-32 blank)");
    }
    const std::string_view id = column(line, 32 + 3 * (i % kRinex2SatsPerLine), 3);
    if (id.size() < 3 || rinex::isBlank(id))
      fail("expected " + std::to_string(head.count) + " satellites in the epoch line, found " +
           std::to_string(i));
    head.rinex2_sats.emplace_back(id);
  }
}

void RinexObservationReader::Impl::readSpecialRecords(int count) {
  ++events;
  for (int i = 0; i < count; ++i) {
    requireLine("a special record of an event epoch (flags 2-5)");
    const std::string_view label = rinex::headerLabel(line);
    if (!label.empty()) applyHeaderLine(label);
  }
}

bool RinexObservationReader::Impl::isDuplicate(const ObservationEpoch& epoch, size_t filled,
                                               const SatId& sat) {
  for (size_t i = 0; i < filled; ++i)
    if (epoch.sats[i].sat == sat) {
      defects.add(rinex_defect::kDuplicateSatellite, lineNo());
      return true;
    }
  return false;
}

void RinexObservationReader::Impl::readSatellites(const EpochHead& head, ObservationEpoch& epoch) {
  if (epoch.sats.size() < static_cast<size_t>(head.count)) epoch.sats.resize(head.count);
  size_t filled = 0;
  for (int i = 0; i < head.count; ++i) {
    SatObservation& sat = epoch.sats[filled];
    sat.signals.clear();
    bool keep = true;
    if (rinex3()) {
      readRinex3Satellite(sat, keep);
    } else {
      readRinex2Satellite(head.rinex2_sats[i], sat);
      keep = sat.sat.prn > 0;
    }
    if (keep && !isDuplicate(epoch, filled, sat.sat)) ++filled;
  }
  epoch.sats.resize(filled);
}

void RinexObservationReader::Impl::readRinex2Satellite(const std::string& id, SatObservation& out) {
  const size_t count = header.rinex2_obs_types.size();
  const size_t line_count = (count + kRinex2ObsPerLine - 1) / kRinex2ObsPerLine;
  const bool known = parseSatId(id, out.sat);
  for (size_t l = 0; l < line_count; ++l) {
    requireLine(("the observation records of satellite " + id).c_str());
    if (known) {
      const size_t first = l * kRinex2ObsPerLine;
      const size_t n = std::min<size_t>(kRinex2ObsPerLine, count - first);
      readFields(line, first, n, columns[systemIndex(out.sat.system)], out);
    }
  }
  if (!known) {
    defects.add(rinex_defect::kBadSatellite, lineNo());
    out.sat.prn = 0;
  }
}

void RinexObservationReader::Impl::readRinex3Satellite(SatObservation& out, bool& keep) {
  requireLine("a satellite observation record");
  if (!parseSatId(column(line, 0, 3), out.sat) || line[0] == ' ') {
    if (line[0] == '>') fail("expected a satellite observation record, found an epoch line");
    defects.add(rinex_defect::kBadSatellite, lineNo());
    keep = false;
    return;
  }
  const std::vector<Column>& cols = columns[systemIndex(out.sat.system)];
  if (cols.empty()) {
    defects.add(rinex_defect::kSystemWithoutObsTypes, lineNo());
    keep = false;
    return;
  }
  readFields(std::string_view(line).substr(3), 0, cols.size(), cols, out);
}

void RinexObservationReader::Impl::readFields(std::string_view text, size_t first_field,
                                              size_t count, const std::vector<Column>& cols,
                                              SatObservation& out) {
  for (size_t k = 0; k < count; ++k) {
    const std::string_view field = column(text, kFieldWidth * k, kFieldWidth);
    if (field.empty()) break;  // trailing blank fields may be cut off
    addSignal(field, cols[first_field + k], out);
  }
}

void RinexObservationReader::Impl::addSignal(std::string_view field, const Column& col,
                                             SatObservation& out) {
  const std::string_view value_text = column(field, 0, 14);
  if (rinex::isBlank(value_text)) return;
  if (!col.mapped()) {
    if (!col.unknown_code) defects.add(rinex_defect::kCodeNotForSystem, lineNo());
    return;
  }
  Signal s;
  std::memcpy(s.code, col.code, 4);
  auto flag = [](std::string_view f, size_t at, int& out_flag) {
    const char c = at < f.size() ? f[at] : ' ';
    if (c == ' ') return true;
    out_flag = c - '0';
    return c >= '0' && c <= '9';
  };
  if (!rinex::parseFixed(value_text, s.value) || !flag(field, 14, s.lli) ||
      !flag(field, 15, s.ssi)) {
    defects.add(rinex_defect::kBadObservationValue, lineNo());
    return;
  }
  out.signals.push_back(s);
}

// ---------------------------------------------------------------------------- public face

RinexObservationReader::RinexObservationReader(const std::string& path)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->open();
}

RinexObservationReader::~RinexObservationReader() = default;

const RinexObservationHeader& RinexObservationReader::header() const {
  return impl_->header;
}
bool RinexObservationReader::next(ObservationEpoch& epoch) {
  return impl_->next(epoch);
}
const DefectTally& RinexObservationReader::defects() const {
  return impl_->defects;
}
double RinexObservationReader::fractionRead() const {
  return impl_->lines->fractionRead();
}

long RinexObservationReader::epochsRead() const {
  return impl_->epochs;
}
long RinexObservationReader::eventRecords() const {
  return impl_->events;
}
const std::string& RinexObservationReader::path() const {
  return impl_->path;
}

}  // namespace ommgps::gnss
