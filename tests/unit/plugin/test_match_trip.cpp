// "Match trip to route (OMMGPS)" against libommgps's own pipeline::runTrip on the same simulated
// trip (the sample route, london-canyon): the same epochs, positions, sources, raw fixes,
// post-processed positions, beacon errors and report; a registry parameter set through its
// Processing name; fixes from a point layer (and its selection); cancel; bad inputs; and a
// run on the dialog's worker thread (QgsProcessingAlgRunnerTask).

// libommgps first: Qt's `signals` macro would rewrite a gnss member of that name.
#include "ommgps/io/csv_table.hpp"
#include "ommgps/io/match_output.hpp"
#include "ommgps/pipeline/match_report.hpp"
#include "ommgps/pipeline/spp_run.hpp"
#include "ommgps/pipeline/trip_runner.hpp"
#include "ommgps/simulation/trip_simulator.hpp"

#include <gtest/gtest.h>
#include <qgsapplication.h>
#include <qgspoint.h>
#include <qgsprocessingalgrunnertask.h>
#include <qgsprocessingparameters.h>
#include <qgsprocessingregistry.h>
#include <qgsprocessingutils.h>
#include <qgsproject.h>
#include <qgsproviderregistry.h>
#include <qgstaskmanager.h>

#include <QEventLoop>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <utility>

#include "../../test_support.hpp"
#include "processing_harness.hpp"

namespace {

namespace fs = std::filesystem;
using ommgps::test::runAlgorithm;
using Files = ommgps::sim::TripFiles;

const fs::path kRoute = ommgps::test::sourceDir() / "data" / "sample-route.geojson";

struct Direct {  // what pipeline::runTrip gives on the same files
  std::vector<ommgps::engine::EpochSolution> epochs;
  long postprocessed = 0;
  ommgps::pipeline::TripRunReport report;
};

class MatchTripTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    trip_ = new fs::path(ommgps::test::scratchDir("plugin-match-trip"));
    auto p = ommgps::sim::presetParameters("london-canyon");
    p.seed = 3;
    ommgps::sim::simulateTrip(p, ommgps::io::readRouteLine(kRoute, {}),
                              (ommgps::test::sourceDir() / "data" / "sample-dtm.tif").string(),
                              *trip_);
  }
  static void TearDownTestSuite() { delete trip_; }
  void SetUp() override {
    out_ = ommgps::test::scratchDir(
        "plugin-match-" +
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  void TearDown() override { QgsProject::instance()->removeAllMapLayers(); }

  static QString file(const char* name) { return QString::fromStdString((*trip_ / name).string()); }
  QString out(const char* name) const { return QString::fromStdString((out_ / name).string()); }

  QVariantMap rinexParameters() const {
    return {{"INPUT", QString::fromStdString(kRoute.string())},
            {"DTM", file(Files::kDtm)},
            {"OBSERVATIONS", file(Files::kObservations)},
            {"NAVIGATION", QStringList{file(Files::kNavigation)}},
            {"ODOMETER", file(Files::kOdometer)},
            {"PULSES_PER_METRE", 4.0},  // the simulator's odometer
            {"BEACONS", file(Files::kBeacons)},
            {"OUTPUT", out("positions.gpkg")},
            {"RAW_FIXES", out("raw.gpkg")},
            {"POSTPROCESSED", out("postprocessed.gpkg")},
            {"BEACONS_OUTPUT", out("beacons.gpkg")},
            {"REPORT", out("report.json")}};
  }

  static Direct runDirect(const ommgps::io::RunParameters& params,
                          ommgps::pipeline::TripStreams streams, bool with_odometer = true,
                          const fs::path& route = kRoute) {
    ommgps::pipeline::TripSetupOptions so;
    so.route = route.string();
    so.dtm = (*trip_ / Files::kDtm).string();
    so.navigation = {(*trip_ / Files::kNavigation).string()};
    const ommgps::pipeline::TripSetup setup(so, params.engine.route);
    ommgps::pipeline::TripRunOptions o;
    o.streams = std::move(streams);
    if (with_odometer) {
      o.streams.odometer = (*trip_ / Files::kOdometer).string();
      o.streams.pulses_per_metre = 4.0;
    }
    o.beacons = (*trip_ / Files::kBeacons).string();
    Direct d;
    o.on_postprocessed = [&](const auto&, auto) { ++d.postprocessed; };
    d.report = *ommgps::pipeline::runTrip(setup, o, params, [&](long, const auto& e) {
      d.epochs.push_back(e);
      return true;
    });
    return d;
  }
  static Direct runDirectRinex(const ommgps::io::RunParameters& params = {},
                               bool with_odometer = true, const fs::path& route = kRoute) {
    ommgps::pipeline::TripStreams s;
    s.observations = (*trip_ / Files::kObservations).string();
    return runDirect(params, s, with_odometer, route);
  }

  static fs::path* trip_;
  fs::path out_;
};
fs::path* MatchTripTest::trip_ = nullptr;

std::vector<QgsFeature> features(const QVariant& output) {
  std::vector<QgsFeature> out;
  auto layer = ommgps::test::openOutput(output);
  if (!layer) return out;
  QgsFeatureIterator it = layer->getFeatures(QgsFeatureRequest().addOrderBy("fid"));
  for (QgsFeature f; it.nextFeature(f);) out.push_back(f);
  return out;
}

void expectSamePositions(const std::vector<QgsFeature>& plugin, const Direct& direct) {
  ASSERT_EQ(plugin.size(), direct.epochs.size());
  for (size_t i = 0; i < plugin.size(); ++i) {
    const auto& e = direct.epochs[i];
    const QgsFeature& f = plugin[i];
    ASSERT_EQ(f.attribute("time").toString().toStdString(), e.time.iso()) << i;
    EXPECT_EQ(f.attribute("source").toString().toStdString(),
              std::string(ommgps::engine::sourceName(e.source)))
        << i;
    // An epoch without a position has no geometry (QGIS writes it to a GeoPackage as EMPTY).
    ASSERT_EQ(f.hasGeometry() && !f.geometry().isEmpty(), e.position.has_value()) << i;
    if (!e.position) continue;
    const QgsPointXY p = f.geometry().asPoint();
    EXPECT_NEAR(p.x(), e.position->point.x(), 1e-6) << i;
    EXPECT_NEAR(p.y(), e.position->point.y(), 1e-6) << i;
    EXPECT_NEAR(f.attribute("chainage").toDouble(), e.position->s2, 1e-6) << i;
  }
}

TEST_F(MatchTripTest, WritesWhatRunTripComputesEpochByEpoch) {
  // GPS alone: with all three of the trip's systems every epoch uses GNSS, and the trip is
  // to exercise both sources.
  auto p = rinexParameters();
  p["SPP_SYSTEMS"] = "G";
  const auto run = runAlgorithm("matchtrip", p);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  ommgps::io::RunParameters params;
  ommgps::io::ParameterRegistry().set(params, "systems", "G");
  const Direct direct = runDirectRinex(params);
  const auto& c = direct.report.epochs;
  ASSERT_GT(c.gps, 0);
  ASSERT_GT(c.odometer, 0);
  EXPECT_EQ(run.outputs["TOTAL_EPOCHS"].toLongLong(), c.total);
  EXPECT_EQ(run.outputs["GPS_EPOCHS"].toLongLong(), c.gps);
  EXPECT_EQ(run.outputs["ODOMETER_EPOCHS"].toLongLong(), c.odometer);
  EXPECT_EQ(run.outputs["NONE_EPOCHS"].toLongLong(), c.none);
  expectSamePositions(features(run.outputs["OUTPUT"]), direct);

  const auto raw = features(run.outputs["RAW_FIXES"]);
  ASSERT_EQ(static_cast<long>(raw.size()), c.raw);
  size_t k = 0;
  for (const auto& e : direct.epochs) {
    if (!e.raw) continue;
    EXPECT_NEAR(raw[k].geometry().asPoint().x(), e.raw->en.x(), 1e-6);
    EXPECT_EQ(raw[k++].attribute("accepted").toInt(), int(e.accepted));
  }
  EXPECT_EQ(static_cast<long>(features(run.outputs["POSTPROCESSED"]).size()), direct.postprocessed);
  EXPECT_FALSE(run.outputs.contains("SATELLITES"));  // optional, and not asked for

  const auto& beacons = *direct.report.ommgps.beacons;
  const auto plugin_beacons = features(run.outputs["BEACONS_OUTPUT"]);
  ASSERT_EQ(plugin_beacons.size(), beacons.beacons.size());
  for (size_t i = 0; i < plugin_beacons.size(); ++i) {
    const double expected = beacons.beacons[i].error_m;
    const QVariant got = plugin_beacons[i].attribute("error_m");
    if (std::isfinite(expected))
      EXPECT_NEAR(got.toDouble(), expected, 1e-9) << i;
    else
      EXPECT_TRUE(got.isNull()) << i;
  }
  EXPECT_NEAR(run.outputs["MEAN_ERROR"].toDouble(), beacons.ommgps.mean, 1e-9);

  // The report is ommgps match's JSON.
  QFile report(run.outputs["REPORT"].toString());
  ASSERT_TRUE(report.open(QIODevice::ReadOnly));
  QJsonObject got = QJsonDocument::fromJson(report.readAll()).object();
  QJsonObject expected =
      QJsonDocument::fromJson(
          QByteArray::fromStdString(ommgps::pipeline::reportJson(direct.report, {})))
          .object();
  for (const char* key : {"seconds", "notes"}) {  // wall time; the route read by QGIS or OGR
    got.remove(key);
    expected.remove(key);
  }
  EXPECT_GT(got.size(), 5);
  EXPECT_EQ(got, expected);
}

// The simulator's route layer states its line's error (accuracy_m, 0 m): read from the QGIS
// layer, it stands for route_sigma_m as where OGR reads the file, so the positions are
// runTrip's on that file, and the report says so.
TEST_F(MatchTripTest, TheRouteLayersStatedErrorStandsForRouteSigma) {
  auto p = rinexParameters();
  p["INPUT"] = file(Files::kRoute);
  const auto run = runAlgorithm("matchtrip", p);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const fs::path route = *trip_ / Files::kRoute;
  expectSamePositions(features(run.outputs["OUTPUT"]), runDirectRinex({}, true, route));
  QFile report(run.outputs["REPORT"].toString());
  ASSERT_TRUE(report.open(QIODevice::ReadOnly));
  const QJsonArray notes = QJsonDocument::fromJson(report.readAll()).object()["notes"].toArray();
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const QJsonValue& n) {
    return n.toString().startsWith("route: its accuracy_m field gives the line's own error, 0 m");
  })) << QJsonDocument(notes).toJson().toStdString();
  // Unread, the line's 2 m move them: the comparison above can tell.
  ommgps::io::RunParameters unread;
  ommgps::io::ParameterRegistry().set(unread, "route_sigma_from_route", "false");
  const Direct other = runDirectRinex(unread, true, route);
  const Direct stated = runDirectRinex({}, true, route);
  double largest = 0.0;
  for (std::size_t i = 0; i < std::min(other.epochs.size(), stated.epochs.size()); ++i) {
    const auto &a = other.epochs[i].position, &b = stated.epochs[i].position;
    if (a && b) largest = std::max(largest, (a->point - b->point).norm());
  }
  EXPECT_GT(largest, 0.01);
}

// A criterion of the paper's loop, and the estimator choice itself, set by their Processing
// names.
TEST_F(MatchTripTest, RegistryParameterIsSetThroughItsProcessingName) {
  auto p = rinexParameters();
  p["ESTIMATOR_ESTIMATOR"] = "paper";
  p["MATCHING_MAX_DISTANCE_ERROR_M"] = 0.5;  // criterion 1 much tighter than the paper's 5 m
  p["SPP_SYSTEMS"] = "G";
  const auto run = runAlgorithm("matchtrip", p);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  ommgps::io::RunParameters paper, params;
  const ommgps::io::ParameterRegistry registry;
  registry.set(paper, "estimator", "paper");
  params = paper;
  registry.set(params, "max_distance_error_m", "0.5");
  const Direct direct = runDirectRinex(params);
  EXPECT_LT(direct.report.epochs.gps, runDirectRinex(paper).report.epochs.gps);
  EXPECT_EQ(run.outputs["GPS_EPOCHS"].toLongLong(), direct.report.epochs.gps);
  expectSamePositions(features(run.outputs["OUTPUT"]), direct);
}

// A value of a plugin table as ommgps match writes it into a CSV: NULL empty, a real as
// %.10g (io::writeDecimal10), an integer or text as is.
std::string cliText(const QVariant& value, ommgps::io::FieldType type) {
  if (value.isNull()) return {};
  if (type == ommgps::io::FieldType::kReal) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", value.toDouble());
    return text;
  }
  return value.toString().toStdString();
}

// The rows of a satellites output against ommgps match's <stem>-satellites.csv: the same
// rows in the same order, every value as the command line prints it, and no geometry.
void expectCommandLinesSatellites(const std::vector<QgsFeature>& got, const fs::path& csv,
                                  long epochs) {
  ommgps::io::CsvTable cli(csv.string());
  const auto& fields = ommgps::io::satelliteFields();
  ASSERT_EQ(cli.header().size(), fields.size());
  size_t rows = 0, used = 0;
  for (; cli.next(); ++rows) {
    ASSERT_LT(rows, got.size());
    const QgsFeature& f = got[rows];
    EXPECT_FALSE(f.hasGeometry()) << rows;
    for (size_t c = 0; c < fields.size(); ++c) {
      ASSERT_EQ(cli.header()[c], fields[c].name);
      EXPECT_EQ(cliText(f.attribute(QString::fromStdString(fields[c].name)), fields[c].type),
                cli.field(c))
          << "row " << rows << " " << fields[c].name;
    }
    used += f.attribute("used").toInt();
  }
  EXPECT_EQ(rows, got.size());
  // Several satellites an epoch (the tight estimator solves with two), most of them used.
  EXPECT_GT(rows, static_cast<size_t>(2 * epochs));
  EXPECT_GT(used, rows / 2);
}

// SATELLITES, asked for, is ommgps match's satellites table on the same files, into a
// GeoPackage (libommgps's writer) and into a temporary layer (QGIS's sink).
TEST_F(MatchTripTest, SatellitesAreTheCommandLinesSatellitesTable) {
  const auto quoted = [](const fs::path& f) { return " '" + f.string() + "'"; };
  const std::string command =
      std::string(OMMGPS_CLI) + " match --route" + quoted(kRoute) + " --dtm" +
      quoted(*trip_ / Files::kDtm) + " --obs" + quoted(*trip_ / Files::kObservations) + " --nav" +
      quoted(*trip_ / Files::kNavigation) + " --odometer" + quoted(*trip_ / Files::kOdometer) +
      " --pulses-per-metre 4 --beacons" + quoted(*trip_ / Files::kBeacons) + " --out" +
      quoted(out_ / "cli.csv") + " --quiet";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const fs::path csv = out_ / "cli-satellites.csv";

  auto p = rinexParameters();
  p["SATELLITES"] = out("satellites.gpkg");
  const auto run = runAlgorithm("matchtrip", p);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const long epochs = run.outputs["TOTAL_EPOCHS"].toLongLong();
  expectCommandLinesSatellites(features(run.outputs["SATELLITES"]), csv, epochs);

  p["SATELLITES"] = QgsProcessing::TEMPORARY_OUTPUT;
  QgsProcessingContext context;
  context.setProject(QgsProject::instance());
  const auto temporary = runAlgorithm("matchtrip", p, context, nullptr);
  ASSERT_TRUE(temporary.ok) << temporary.errors.toStdString();
  auto* layer = qobject_cast<QgsVectorLayer*>(
      QgsProcessingUtils::mapLayerFromString(temporary.outputs["SATELLITES"].toString(), context));
  ASSERT_NE(layer, nullptr);
  EXPECT_EQ(layer->wkbType(), QgsWkbTypes::NoGeometry);
  std::vector<QgsFeature> rows;
  QgsFeatureIterator it = layer->getFeatures();
  for (QgsFeature f; it.nextFeature(f);) rows.push_back(f);
  expectCommandLinesSatellites(rows, csv, epochs);
}

TEST_F(MatchTripTest, BadRegistryValueNamesTheProcessingParameter) {
  auto p = rinexParameters();
  p["SPP_SYSTEMS"] = "X";
  const auto run = runAlgorithm("matchtrip", p);
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("SPP_SYSTEMS")) << run.errors.toStdString();
}

TEST_F(MatchTripTest, FixesFromAPointLayerAndItsSelection) {
  const auto first = runAlgorithm("matchtrip", rinexParameters());
  ASSERT_TRUE(first.ok) << first.errors.toStdString();
  // The raw fixes of the RINEX run, a point layer with time, nsat, pdop, hdop: as fixes.
  const QString fixes_path = first.outputs["RAW_FIXES"].toString();
  auto* fixes = new QgsVectorLayer(fixes_path, "fixes", "ogr");
  ASSERT_TRUE(fixes->isValid());
  QgsProject::instance()->addMapLayer(fixes);
  auto p = rinexParameters();
  p.remove("OBSERVATIONS");
  p.remove("NAVIGATION");
  p["FIXES"] = fixes->id();
  p["FIX_TIME_FIELD"] = "time";
  p["RAW_FIXES"] = out("raw_from_fixes.gpkg");  // not over the layer being read
  const auto run = runAlgorithm("matchtrip", p);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  ommgps::pipeline::TripStreams s;
  s.fixes = QgsProviderRegistry::instance()
                ->decodeUri("ogr", fixes_path)
                .value("path")
                .toString()
                .toStdString();
  const Direct direct = runDirect({}, s);
  EXPECT_EQ(run.outputs["GPS_EPOCHS"].toLongLong(), direct.report.epochs.gps);
  expectSamePositions(features(run.outputs["OUTPUT"]), direct);

  // Only the selected features: the first 100 fixes give the only raw positions.
  QgsFeatureIds first_100;
  QgsFeatureIterator it = fixes->getFeatures(QgsFeatureRequest().addOrderBy("fid").setLimit(100));
  for (QgsFeature f; it.nextFeature(f);) first_100 << f.id();
  fixes->selectByIds(first_100);
  p["FIXES"] = QVariant::fromValue(QgsProcessingFeatureSourceDefinition(fixes->id(), true));
  p["RAW_FIXES"] = out("raw_selected.gpkg");
  const auto selected = runAlgorithm("matchtrip", p);
  ASSERT_TRUE(selected.ok) << selected.errors.toStdString();
  EXPECT_EQ(features(selected.outputs["RAW_FIXES"]).size(), 100u);
}

TEST_F(MatchTripTest, CancelStopsTheRunAndWritesNothing) {
  ommgps::test::RecordingFeedback cancel_at_30_percent(30.0);
  const auto run = runAlgorithm("matchtrip", rinexParameters(), &cancel_at_30_percent);
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("canceled")) << run.errors.toStdString();
  EXPECT_FALSE(fs::exists(out_ / "positions.gpkg"));
  EXPECT_FALSE(fs::exists(out_ / "report.json"));
}

// The tight estimator (the default) runs without an odometer, as runTrip does.
TEST_F(MatchTripTest, TheTightEstimatorRunsWithoutAnOdometer) {
  auto p = rinexParameters();
  p.remove("ODOMETER");
  p.remove("PULSES_PER_METRE");
  const auto run = runAlgorithm("matchtrip", p);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const Direct direct = runDirectRinex({}, false);
  EXPECT_EQ(direct.report.epochs.odometer, 0);
  EXPECT_GT(direct.report.epochs.gps, 100);
  expectSamePositions(features(run.outputs["OUTPUT"]), direct);
}

TEST_F(MatchTripTest, BadInputsAreNamed) {
  auto no_odometer = rinexParameters();
  no_odometer.remove("ODOMETER");
  no_odometer["ESTIMATOR_ESTIMATOR"] = "paper";  // tight runs without one
  auto both = rinexParameters();
  QgsVectorLayer* points = ommgps::test::addMemoryLayer("Point?crs=EPSG:27700&field=time:string",
                                                        {"Point(528000 181000)"}, "fixes");
  both["FIXES"] = points->id();
  auto neither = rinexParameters();
  neither.remove("OBSERVATIONS");
  auto geographic = rinexParameters();
  geographic["INPUT"] = QString::fromStdString(
      (ommgps::test::sourceDir() / "tests/desktop/data/route_4326.geojson").string());
  auto no_navigation = rinexParameters();
  no_navigation.remove("NAVIGATION");
  const std::pair<QVariantMap, const char*> cases[] = {{no_odometer, "estimator=tight"},
                                                       {both, "exactly one"},
                                                       {neither, "exactly one"},
                                                       {geographic, "geographic"},
                                                       {no_navigation, "navigation"}};
  for (const auto& [parameters, message] : cases) {
    const auto run = runAlgorithm("matchtrip", parameters);
    EXPECT_FALSE(run.ok) << message;
    EXPECT_TRUE(run.errors.contains(message)) << message << ": " << run.errors.toStdString();
  }
}

TEST_F(MatchTripTest, RunsOnTheDialogsWorkerThread) {
  const auto run = ommgps::test::runInTask("matchtrip", rinexParameters());
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  expectSamePositions(features(run.outputs["OUTPUT"]), runDirectRinex());
}

// The beacons and statistics of an "Evaluate accuracy at beacons" run against runTrip's own
// beacon evaluation: beacon i's errors to tolerance[i] metres, the statistics to twice the
// largest (a range moves with both its ends); on_route: the truth points too (x, y,
// chainage) and the along- and cross-track errors, which the track line moves at bends.
void expectRunTripsBeaconErrors(const ommgps::test::RunResult& run,
                                const ommgps::pipeline::TripRunReport& direct,
                                const std::vector<double>& tolerances, bool on_route) {
  const auto& expected = *direct.ommgps.beacons;
  const auto got = features(run.outputs["OUTPUT"]);
  ASSERT_EQ(got.size(), expected.beacons.size());
  ASSERT_EQ(direct.beacons.size(), expected.beacons.size());
  ASSERT_EQ(tolerances.size(), expected.beacons.size());
  const double tolerance = 2.0 * *std::max_element(tolerances.begin(), tolerances.end());
  for (size_t i = 0; i < got.size(); ++i) {
    const auto& b = expected.beacons[i];
    const auto& truth = direct.beacons[i];
    EXPECT_EQ(got[i].attribute("id").toString().toStdString(), b.id);
    std::vector<std::pair<const char*, double>> fields{{"error_m", b.error_m},
                                                       {"gps_error_m", b.gps_error_m}};
    if (on_route) {
      fields.insert(fields.end(), {{"x", truth.truth.x()},
                                   {"y", truth.truth.y()},
                                   {"chainage", truth.chainage_m},
                                   {"along_m", b.along_m},
                                   {"cross_m", b.cross_m.value_or(std::nan(""))}});
    }
    for (const auto& [field, value] : fields) {
      if (std::isfinite(value)) {
        EXPECT_NEAR(got[i].attribute(field).toDouble(), value, tolerances[i]) << field << " " << i;
      } else {
        EXPECT_TRUE(got[i].attribute(field).isNull()) << field << " " << i;
      }
    }
  }
  EXPECT_NEAR(run.outputs["MEAN_ERROR"].toDouble(), expected.ommgps.mean, tolerance);
  EXPECT_NEAR(run.outputs["GPS_ONLY_MEAN_ERROR"].toDouble(), expected.gps_only.mean, tolerance);
  const auto rows = features(run.outputs["STATISTICS"]);
  ASSERT_EQ(rows.size(), 3u);
  const std::pair<const char*, const ommgps::evaluation::ErrorStatistics*> sets[] = {
      {"ommgps", &expected.ommgps},
      {"ommgps_95", &expected.ommgps_cutoff.kept},
      {"gps_only", &expected.gps_only}};
  for (size_t i = 0; i < 3; ++i) {
    const auto& s = *sets[i].second;
    EXPECT_EQ(rows[i].attribute("set").toString().toStdString(), sets[i].first);
    EXPECT_EQ(rows[i].attribute("n").toLongLong(), static_cast<long long>(s.n));
    for (const auto& [column, value] : {std::pair{"mean", s.mean},
                                        {"sd", s.sd},
                                        {"range", s.range},
                                        {"min", s.min},
                                        {"max", s.max}}) {
      EXPECT_NEAR(rows[i].attribute(column).toDouble(), value, tolerance)
          << sets[i].first << " " << column;
    }
  }
}

// Whether the track line runs on R at chainage s: the two positioned epochs whose chainages
// bracket s (the pair nearest in time to t) have no vertex of R between them, so that the
// chord joining them is R itself.
bool trackOnRoute(const std::vector<QgsFeature>& positions, const ommgps::geo::Route& route,
                  double s, const ommgps::GpsTime& t) {
  const QgsFeature* before = nullptr;
  std::optional<std::pair<double, double>> chord;  // the bracketing chainages
  double nearest = std::numeric_limits<double>::infinity();
  for (const QgsFeature& f : positions) {
    if (!f.hasGeometry() || f.geometry().isEmpty()) continue;
    if (before) {
      const double a = before->attribute("chainage").toDouble();
      const double b = f.attribute("chainage").toDouble();
      const auto at = ommgps::GpsTime::parseIso(f.attribute("time").toString().toStdString());
      const double dt = std::fabs(*at - t);
      if (std::min(a, b) <= s && s <= std::max(a, b) && dt < nearest) {
        nearest = dt;
        chord = std::minmax(a, b);
      }
    }
    before = &f;
  }
  if (!chord) return false;
  for (std::size_t v = 0; v < route.vertices().size(); ++v) {
    const double vertex = route.chainage2d(v);
    if (chord->first < vertex && vertex < chord->second) return false;
  }
  return true;
}

// "Evaluate accuracy at beacons" on the positions and raw fixes Match trip wrote, without
// the route: the route line is then the track (chords between epochs), which is R except
// where a chord cuts a bend. Every beacon whose foot point lies on a stretch where the track
// runs on R has runTrip's truth point and errors; at a bend the truth point is on the chord,
// off R (0.70 m at B08 of this trip, where the epochs at 3007.3 and 3016.8 m straddle the
// corner), and by the triangle inequality each error moves by at most as much.
TEST_F(MatchTripTest, EvaluateBeaconsOnTheMatchedTripGivesRunTripsErrors) {
  const auto match = runAlgorithm("matchtrip", rinexParameters());
  ASSERT_TRUE(match.ok) << match.errors.toStdString();
  const QVariantMap p{
      {"POSITIONS", match.outputs["OUTPUT"]}, {"RAW_FIXES", match.outputs["RAW_FIXES"]},
      {"BEACONS", file(Files::kBeacons)},     {"OUTPUT", out("accuracy.gpkg")},
      {"STATISTICS", out("statistics.gpkg")}, {"OUTPUT_HTML", out("report.html")}};
  const auto run = runAlgorithm("evaluatebeacons", p);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const Direct direct = runDirectRinex();
  ommgps::pipeline::TripSetupOptions so;
  so.route = kRoute.string();
  const ommgps::pipeline::TripSetup setup(so, ommgps::io::RunParameters().engine.route);
  const auto positions = features(match.outputs["OUTPUT"]);
  const auto got = features(run.outputs["OUTPUT"]);
  ASSERT_EQ(got.size(), direct.report.beacons.size());
  std::vector<double> tolerances;
  int at_bends = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    const auto& truth = direct.report.beacons[i];
    const QgsPointXY b = got[i].geometry().asPoint();
    const double shift = std::hypot(b.x() - truth.truth.x(), b.y() - truth.truth.y());
    if (trackOnRoute(positions, setup.route(), truth.chainage_m, truth.t)) {
      EXPECT_LT(shift, 1e-6) << truth.id;
    } else {
      ++at_bends;
    }
    tolerances.push_back(std::max(shift, 1e-9));
  }
  EXPECT_EQ(at_bends, 1);
  expectRunTripsBeaconErrors(run, direct.report, tolerances, false);
  EXPECT_TRUE(fs::exists(out_ / "report.html"));

  auto neither = p;
  neither.remove("BEACONS");
  const auto bad = runAlgorithm("evaluatebeacons", neither);
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(bad.errors.contains("exactly one")) << bad.errors.toStdString();
}

// The same with the route Match trip was given (INPUT): the beacons are located on its
// offset line as runTrip locates them, so every error and statistic is runTrip's (equal to
// the last bit on this trip; 1e-9 m allows for the GeoPackage's round trip of the positions).
TEST_F(MatchTripTest, EvaluateBeaconsWithTheRouteIsRunTripsEvaluation) {
  const auto match = runAlgorithm("matchtrip", rinexParameters());
  ASSERT_TRUE(match.ok) << match.errors.toStdString();
  const QVariantMap p{{"INPUT", QString::fromStdString(kRoute.string())},
                      {"POSITIONS", match.outputs["OUTPUT"]},
                      {"RAW_FIXES", match.outputs["RAW_FIXES"]},
                      {"BEACONS", file(Files::kBeacons)},
                      {"OUTPUT", out("accuracy.gpkg")},
                      {"STATISTICS", out("statistics.gpkg")}};
  const auto run = runAlgorithm("evaluatebeacons", p);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const auto report = runDirectRinex().report;
  expectRunTripsBeaconErrors(run, report, std::vector<double>(report.beacons.size(), 1e-9), true);

  // A route in another CRS than the positions is not the one Match trip was given.
  auto other_crs = p;
  other_crs["INPUT"] = ommgps::test::addMemoryLayer("LineString?crs=EPSG:3857",
                                                    {"LINESTRING(0 0, 100 0)"}, "mercator")
                           ->id();
  const auto bad = runAlgorithm("evaluatebeacons", other_crs);
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(
      bad.errors.contains("layer 'mercator': is in EPSG:3857 but the positions are in "
                          "EPSG:27700"))
      << bad.errors.toStdString();
}

// "Compute GPS positions" against pipeline::SppRun on the same RINEX files and DTM (the registry's
// antenna height, 4 m): the same epochs, status, satellites and positions, in EPSG:4979.
TEST_F(MatchTripTest, ComputeGpsPositionsIsSppRunEpochByEpoch) {
  const QVariantMap p{{"OBSERVATIONS", file(Files::kObservations)},
                      {"NAVIGATION", QStringList{file(Files::kNavigation)}},
                      {"DTM", file(Files::kDtm)},
                      {"OUTPUT_CRS", "EPSG:4979"},
                      {"OUTPUT", out("spp.gpkg")}};
  ommgps::test::RecordingFeedback feedback;
  const auto run = runAlgorithm("computegpspositions", p, &feedback);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  EXPECT_GE(feedback.progress(), 99.0);  // the share of the RINEX file read
  ommgps::pipeline::SppRunOptions o;
  o.observations = (*trip_ / Files::kObservations).string();
  o.navigation = {(*trip_ / Files::kNavigation).string()};
  o.dtm = (*trip_ / Files::kDtm).string();
  o.dtm_crs = "EPSG:27700";
  o.antenna_height_m = 4.0;
  std::vector<std::pair<ommgps::GpsTime, ommgps::gnss::SppSolution>> expected;
  ommgps::pipeline::SppRun spp(o);
  const auto summary = spp.run([&](const auto& t, const auto& s) {
    expected.emplace_back(t, s);
    return true;
  });
  EXPECT_EQ(run.outputs["EPOCHS"].toLongLong(), summary.epochs);
  EXPECT_EQ(run.outputs["SOLVED"].toLongLong(), summary.solved);
  ASSERT_GT(summary.solved, 100);
  const auto got = features(run.outputs["OUTPUT"]);
  ASSERT_EQ(got.size(), expected.size());
  long aided = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    const auto& [t, s] = expected[i];
    EXPECT_EQ(got[i].attribute("time").toString().toStdString(), t.iso()) << i;
    EXPECT_EQ(got[i].attribute("nsat").toInt(), s.nsat) << i;
    EXPECT_EQ(got[i].attribute("status").toString() == "ok", s.ok()) << i;
    aided += got[i].attribute("height_aided").toInt();
    if (!s.ok()) continue;
    const ommgps::Geodetic g = ommgps::ecefToGeodetic(s.position);
    const QgsPoint* at = qgsgeometry_cast<const QgsPoint*>(got[i].geometry().constGet());
    ASSERT_NE(at, nullptr) << i;
    EXPECT_NEAR(at->x(), g.lon * ommgps::kRadToDeg, 1e-9) << i;
    EXPECT_NEAR(at->y(), g.lat * ommgps::kRadToDeg, 1e-9) << i;
    EXPECT_NEAR(at->z(), g.h, 1e-6) << i;
  }
  EXPECT_GT(aided, 0);

  ommgps::test::RecordingFeedback cancel_at_start(0.0);
  auto cancelled = p;
  cancelled["OUTPUT"] = out("spp_cancelled.gpkg");
  EXPECT_FALSE(runAlgorithm("computegpspositions", cancelled, &cancel_at_start).ok);
  EXPECT_FALSE(fs::exists(out_ / "spp_cancelled.gpkg"));
  ommgps::test::RecordingFeedback cancel_half_way(50.0);  // fires only if progress is shown
  EXPECT_FALSE(runAlgorithm("computegpspositions", cancelled, &cancel_half_way).ok);
  EXPECT_FALSE(fs::exists(out_ / "spp_cancelled.gpkg"));
  auto no_navigation = p;
  no_navigation.remove("NAVIGATION");
  const auto bad = runAlgorithm("computegpspositions", no_navigation);
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(bad.errors.contains("NAVIGATION")) << bad.errors.toStdString();
}

TEST(MatchTripDefinition, EveryRegistryParameterIsAProcessingParameter) {
  runAlgorithm("matchtrip", {});  // registers the provider
  const QgsProcessingAlgorithm* a =
      QgsApplication::processingRegistry()->algorithmById("ommgps:matchtrip");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->group().toStdString(), "Positioning");
  const ommgps::io::ParameterRegistry registry;
  for (const auto& info : registry.parameters()) {
    const QString name = QString::fromStdString(info.group + "_" + info.name).toUpper();
    const QgsProcessingParameterDefinition* d = a->parameterDefinition(name);
    ASSERT_NE(d, nullptr) << name.toStdString();
    EXPECT_TRUE(d->help().contains(QString::fromStdString(info.meaning))) << name.toStdString();
  }
  EXPECT_FALSE(a->parameterDefinition("ROUTE_OFFSET_M")->flags() &
               QgsProcessingParameterDefinition::FlagAdvanced);
  EXPECT_TRUE(a->parameterDefinition("ODOMETER_K")->flags() &
              QgsProcessingParameterDefinition::FlagAdvanced);
  for (const char* output : {"OUTPUT", "RAW_FIXES", "TOTAL_EPOCHS", "GPS_EPOCHS", "ODOMETER_EPOCHS",
                             "NONE_EPOCHS", "MEAN_ERROR", "REPORT", "SATELLITES"}) {
    EXPECT_NE(a->outputDefinition(output), nullptr) << output;
  }
  // A table, off unless asked for: existing models and the panel get no new layer.
  const auto* satellites =
      dynamic_cast<const QgsProcessingParameterFeatureSink*>(a->parameterDefinition("SATELLITES"));
  ASSERT_NE(satellites, nullptr);
  EXPECT_EQ(satellites->dataType(), QgsProcessing::TypeVector);
  EXPECT_TRUE(satellites->flags() & QgsProcessingParameterDefinition::FlagOptional);
  EXPECT_FALSE(satellites->createByDefault());
}

}  // namespace
