#pragma once
// Streaming reader of RINEX observation files: versions 2.10/2.11 and 3.02-3.05 (2.x and
// 3.x in general), plain or gzip, and Compact RINEX 1.0/3.0 (also gzipped), detected from
// the content, not the file name. One epoch is held at a time.
//
// What it delivers:
//  - every signal under its RINEX 3 code (RINEX 2 names mapped, rinex_observation_codes.hpp),
//    with LLI and SSI (0 where blank); blank observations are absent, not zero;
//  - epoch times in GPS time: the file's time system (TIME OF FIRST OBS, else the file's
//    satellite system) is converted: GLO (UTC(SU)) with leap seconds, GAL = GPST,
//    BDT = GPST - 14 s, QZS = GPST;
//  - epoch flags 0, 1 (power failure before this epoch) and 6 (cycle-slip records) as
//    epochs; flags 2-5 (moving antenna, new site, header records, external event) are not
//    epochs: header records following flags 3/4 update header(), all are counted.
// A malformed line throws InputError (file, line, what was expected); recoverable defects
// are skipped and counted in defects() (kinds in rinex_defects.hpp).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/observation.hpp"
#include "ommgps/gnss/rinex_defects.hpp"

namespace ommgps::gnss {

struct RinexObservationHeader {
  double version = 0.0;          // RINEX VERSION / TYPE, e.g. 2.11, 3.05
  char file_system = 'G';        // G, R, E, C, J, S or M (mixed), as the header says
  double compact_version = 0.0;  // CRINEX version (1.0 or 3.0) if the file was Hatanaka
  std::string marker_name, marker_number, receiver_type, antenna_type;
  std::optional<Vec3> approx_position;    // APPROX POSITION XYZ, ECEF m; 0,0,0 = absent
  Vec3 antenna_delta_hen = Vec3::Zero();  // ANTENNA: DELTA H/E/N, m
  double interval = 0.0;                  // INTERVAL, s; 0 where absent
  // Observation codes per system, in file column order, as RINEX 3 codes. For RINEX 2 the
  // one type list is mapped for each system seen in the file type (M: G, R, E, C, J, S).
  std::map<System, std::vector<std::string>> obs_types;
  std::vector<std::string> rinex2_obs_types;  // RINEX 2 "# / TYPES OF OBSERV" as written
  std::string time_system;                    // GPS, GLO, GAL, BDT, QZS or IRN
  std::optional<GpsTime> first_obs;           // TIME OF FIRST OBS, converted to GPST
  std::optional<int> leap_seconds;            // LEAP SECONDS where given
  std::map<int, int> glonass_frequency;       // GLONASS SLOT / FRQ #: slot -> channel k
  std::string signal_strength_unit;           // SIGNAL STRENGTH UNIT, e.g. DBHZ
};

class RinexObservationReader {
 public:
  // Opens and reads the header. Throws InputError if the file cannot be read, is no
  // observation file, has an unsupported version or a malformed header.
  explicit RinexObservationReader(const std::string& path);
  ~RinexObservationReader();
  RinexObservationReader(const RinexObservationReader&) = delete;
  RinexObservationReader& operator=(const RinexObservationReader&) = delete;

  const RinexObservationHeader& header() const;

  // Fills epoch with the next observation epoch (its previous contents are replaced,
  // capacity reused); false at the end of the file. Throws InputError on a malformed line.
  bool next(ObservationEpoch& epoch);

  const DefectTally& defects() const;
  long epochsRead() const;      // epochs delivered so far
  double fractionRead() const;  // share of the file read so far, 0 to 1 (LineSource)
  long eventRecords() const;    // epoch-flag 2-5 records met so far
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::gnss
