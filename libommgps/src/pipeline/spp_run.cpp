#include "ommgps/pipeline/spp_run.hpp"

#include <cmath>
#include <optional>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/geo/terrain.hpp"
#include "ommgps/gnss/navigation_coverage.hpp"
#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/spp_solver.hpp"
#include "ommgps/gnss/spp_velocity.hpp"

namespace ommgps::pipeline {
namespace {

// h_aid = DTM height + geoid undulation + antenna height at a horizontal position (7.8).
class HeightAid {
 public:
  explicit HeightAid(const SppRunOptions& o)
      : terrain_(o.dtm, o.dtm_crs),
        to_dtm_("EPSG:4326", o.dtm_crs),
        offset_m_(o.geoid_m + o.antenna_height_m) {}

  // Where the DTM has no height at the aid point (outside it, NODATA) the last height found
  // is used: the terrain is continuous where the vehicle drives. NaN before any was found.
  double at(const Vec3& ecef) {
    const Geodetic g = ecefToGeodetic(ecef);
    const auto en = to_dtm_.forward(Vec2(g.lon * kRadToDeg, g.lat * kRadToDeg));
    const auto h = en ? terrain_.height(*en) : std::nullopt;
    if (h) last_ = *h + offset_m_;
    return last_;
  }

 private:
  geo::Terrain terrain_;
  geo::CrsTransform to_dtm_;
  double offset_m_;
  double last_ = NAN;
};

gnss::NavigationStore readNavigation(const SppRunOptions& o) {
  if (o.navigation.empty()) throw InputError(o.observations, "no navigation file given");
  gnss::NavigationStore nav;
  for (const auto& path : o.navigation) nav.add(gnss::readRinexNavigation(path));
  return nav;
}

// A reduced-set run (max_satellites) starts from a full-set solution (7.8).
std::optional<gnss::SppSolver> seederFor(const gnss::SppOptions& o) {
  if (o.max_satellites <= 0) return std::nullopt;
  gnss::SppOptions full = o;
  full.max_satellites = 0;
  return gnss::SppSolver(full);
}

}  // namespace

struct SppRun::Impl {
  explicit Impl(const SppRunOptions& o)
      : options(o),
        solver(o.spp),
        seeder(seederFor(o.spp)),
        nav(readNavigation(o)),
        height(o.dtm.empty() ? nullptr : std::make_unique<HeightAid>(o)),
        reader(o.observations),
        coverage(nav, reader.header(), o.observations, o.navigation, o.spp.systems) {
    aid.sigma_h_m = o.sigma_h_m;
    // With a DTM the header position is a usable first aid point, however old.
    if (height && reader.header().approx_position) last = reader.header().approx_position;
  }

  // The aiding of this epoch, or nullptr where there is no a priori position at all.
  const gnss::SppAiding* aiding(const gnss::ObservationEpoch& epoch) {
    if (last && !height && epoch.time - last_time > options.apriori_max_age_s) last.reset();
    std::optional<Vec3> apriori = last;
    if (!apriori && seeder) {
      const gnss::SppSolution seed = seeder->solve(epoch, nav);
      if (seed.ok()) apriori = seed.position;
    }
    if (!apriori) return nullptr;
    aid.apriori_ecef = *apriori;
    aid.height_m = height ? height->at(*apriori) : NAN;
    return &aid;
  }

  gnss::SppSolution solve(const gnss::ObservationEpoch& epoch) {
    gnss::SppSolution s = solver.solve(epoch, nav, aiding(epoch));
    if (options.spp.doppler_velocity) {
      if (const auto v = gnss::solveVelocity(epoch, s, nav, options.spp)) {
        s.velocity = v->velocity;
        s.clock_drift_mps = v->clock_drift_mps;
      }
    }
    if (s.ok()) {
      last = s.position;
      last_time = epoch.time;
    }
    return s;
  }

  SppRunOptions options;
  gnss::SppSolver solver;
  std::optional<gnss::SppSolver> seeder;
  gnss::NavigationStore nav;
  std::unique_ptr<HeightAid> height;
  gnss::RinexObservationReader reader;
  gnss::CoverageWatch coverage;
  gnss::SppAiding aid;
  std::optional<Vec3> last;  // the a priori position: the last solution (or header)
  GpsTime last_time;
  gnss::ObservationEpoch current;  // reused: the reader keeps its capacity
};

SppRun::SppRun(const SppRunOptions& options) : impl_(std::make_unique<Impl>(options)) {}
SppRun::~SppRun() = default;

SppRunSummary SppRun::run(const SppEpochCallback& on_epoch) {
  SppRunSummary summary;
  while (impl_->reader.next(impl_->current)) {
    impl_->coverage.observe(impl_->current.time);
    const gnss::SppSolution s = impl_->solve(impl_->current);
    ++summary.epochs;
    if (s.ok()) ++summary.solved;
    if (on_epoch && !on_epoch(impl_->current.time, s)) {
      summary.cancelled = true;
      return summary;
    }
  }
  if (const std::string w = impl_->coverage.finish(); !w.empty()) summary.warnings.push_back(w);
  for (gnss::System system : impl_->options.spp.systems) {
    const std::vector<std::string> sats = impl_->nav.unhealthy(system);
    if (sats.empty()) continue;
    std::string list;
    for (const auto& s : sats) list += (list.empty() ? "" : ", ") + s;
    summary.warnings.push_back("the navigation data marks every record of " + list +
                               " unhealthy for the signal used: not used");
  }
  return summary;
}

const gnss::RinexObservationReader& SppRun::observations() const {
  return impl_->reader;
}

}  // namespace ommgps::pipeline
