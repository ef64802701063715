#pragma once
// The outputs of a matched trip, written whole or not at all: a GeoPackage with the layers
// `positions` (one feature per epoch), `raw_fixes` (one per Raw), `postprocessed` (the
// smoothed positions), `beacons` (accuracy at each beacon) and `satellites` (a table without
// geometry: each satellite's residual and weight at each epoch), or a CSV of the positions
// with the other tables beside it as <stem>-raw_fixes.csv, <stem>-postprocessed.csv,
// <stem>-beacons.csv and <stem>-satellites.csv (each written, if only its header, as the
// GeoPackage has every layer), or the same tables into a LayerSink. The column names are a
// contract (README).

#include <memory>
#include <string>
#include <vector>

#include "ommgps/engine/epoch_solution.hpp"
#include "ommgps/engine/estimator.hpp"
#include "ommgps/evaluation/beacon_evaluation.hpp"
#include "ommgps/io/vector_writer.hpp"

namespace ommgps::io {

// A positions-table column: its name, type and how an epoch fills it.
struct EpochColumn {
  const char* name;
  FieldType type;
  FieldValue (*value)(const engine::EpochSolution&);
  bool paper_only = false;  // the paper's loop only: NULL under the tight estimator
};
const std::vector<EpochColumn>& positionColumns();
const std::vector<EpochColumn>& rawFixColumns();
std::vector<FieldDef> fieldsOf(const std::vector<EpochColumn>& columns);
std::vector<FieldValue> rowOf(const std::vector<EpochColumn>& columns,
                              const engine::EpochSolution& epoch);
// rowOf into `row`, whose storage is reused: for a writer called once per epoch.
void fillRow(const std::vector<EpochColumn>& columns, const engine::EpochSolution& epoch,
             std::vector<FieldValue>& row);
// The columns of the postprocessed and beacons tables and one row of each, for callers
// that write the tables elsewhere (the QGIS plugin's sinks).
const std::vector<FieldDef>& postprocessedFields();
std::vector<FieldValue> postprocessedRow(const engine::SmoothedEpoch& e, std::optional<double> z);
const std::vector<FieldDef>& satelliteFields();
std::vector<FieldValue> satelliteRow(const GpsTime& t, const engine::SatelliteResidual& s);
const std::vector<FieldDef>& beaconFields();
std::vector<FieldValue> beaconRow(const evaluation::BeaconError& error,
                                  const evaluation::Beacon& beacon);

class MatchOutput {
 public:
  // path ending in .gpkg or .csv (InputError otherwise); crs: the route CRS.
  MatchOutput(const std::string& path, const std::string& crs);
  // The same tables, row by row, into the caller's sink (which must outlive this).
  explicit MatchOutput(LayerSink& sink);
  ~MatchOutput();  // without commit() nothing replaces an existing output

  // The files an output path stands for: the GeoPackage, or the CSV and those beside it.
  static std::vector<std::string> files(const std::string& path);

  // The epoch's position and its satellites.
  void add(const engine::EpochSolution& epoch);
  // Its raw fix (epoch.raw set), once its estimated error is known.
  void addRawFix(const engine::EpochSolution& epoch);
  void addPostprocessed(const engine::SmoothedEpoch& e, std::optional<double> z);
  void addBeacons(const evaluation::BeaconReport& report,
                  const std::vector<evaluation::Beacon>& beacons);
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::io
