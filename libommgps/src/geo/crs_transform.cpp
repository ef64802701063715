#include "ommgps/geo/crs_transform.hpp"

#include <cmath>
#include <cstdio>

#include "ommgps/core/input_error.hpp"
#include "proj_context.hpp"

namespace ommgps::geo {
namespace {
using detail::PjPtr;

CrsKind kindOf(PJ_CONTEXT* ctx, const PJ* crs) {
  switch (proj_get_type(crs)) {
    case PJ_TYPE_GEOGRAPHIC_2D_CRS:
    case PJ_TYPE_GEOGRAPHIC_3D_CRS:
      return CrsKind::kGeographic;
    case PJ_TYPE_PROJECTED_CRS:
      return CrsKind::kProjected;
    case PJ_TYPE_GEOCENTRIC_CRS:
      return CrsKind::kGeocentric;
    case PJ_TYPE_COMPOUND_CRS:
      return CrsKind::kCompound;
    case PJ_TYPE_VERTICAL_CRS:
      return CrsKind::kVertical;
    case PJ_TYPE_BOUND_CRS: {  // a CRS with a TOWGS84 clause: what matters is its base
      const PjPtr base(proj_get_source_crs(ctx, crs));
      return base ? kindOf(ctx, base.get()) : CrsKind::kOther;
    }
    default:
      return CrsKind::kOther;
  }
}

std::optional<std::array<double, 4>> areaOfUse(PJ_CONTEXT* ctx, const PJ* crs) {
  double west = 0, south = 0, east = 0, north = 0;
  if (!proj_get_area_of_use(ctx, crs, &west, &south, &east, &north, nullptr) || west < -180.0) {
    return std::nullopt;
  }
  return std::array<double, 4>{west, south, east, north};
}

// The middle of the CRS's area of use (WGS84 lon/lat), where the chosen operations are probed.
Vec2 areaCentre(const std::optional<std::array<double, 4>>& area) {
  if (!area) return {0.0, 0.0};
  auto [west, south, east, north] = *area;
  if (east < west) east += 360.0;  // an area across the antimeridian
  return {0.5 * (west + east), 0.5 * (south + north)};
}

std::string idOf(const PJ* crs) {
  const char* auth = proj_get_id_auth_name(crs, 0);
  const char* code = proj_get_id_code(crs, 0);
  return auth && code ? std::string(auth) + ":" + code : "";
}
}  // namespace

CrsInfo describeCrs(const std::string& text) {
  const detail::ContextPtr ctx = detail::makeContext({});
  const PjPtr crs = detail::createCrs(ctx.get(), text);
  CrsInfo info;
  info.kind = kindOf(ctx.get(), crs.get());
  info.name = proj_get_name(crs.get()) ? proj_get_name(crs.get()) : "";
  info.id = idOf(crs.get());
  info.wkt = detail::wkt(ctx.get(), crs.get());
  info.horizontal = info.kind;
  info.horizontal_wkt = info.wkt;
  info.area_of_use = areaOfUse(ctx.get(), crs.get());
  info.area_centre = areaCentre(info.area_of_use);
  if (info.kind == CrsKind::kCompound) {
    const PjPtr horizontal(proj_crs_get_sub_crs(ctx.get(), crs.get(), 0));
    info.horizontal = horizontal ? kindOf(ctx.get(), horizontal.get()) : CrsKind::kOther;
    info.horizontal_wkt = horizontal ? detail::wkt(ctx.get(), horizontal.get()) : "";
  }
  return info;
}

// Norway's and Svalbard's zone exceptions are ignored: the zone is a working frame only.
int utmEpsg(double lon_deg, double lat_deg) {
  const double lon = std::fmod(std::fmod(lon_deg + 180.0, 360.0) + 360.0, 360.0);
  int zone = static_cast<int>(std::floor(lon / 6.0)) + 1;
  if (zone > 60) zone = 60;
  return (lat_deg >= 0.0 ? 32600 : 32700) + zone;
}

std::string utmDescription(int epsg) {
  char text[64];
  std::snprintf(text, sizeof text, "EPSG:%d (WGS 84 / UTM zone %d%c)", epsg, epsg % 100,
                epsg < 32700 ? 'N' : 'S');
  return text;
}

struct CrsTransform::Impl {
  detail::ContextPtr ctx;  // declared first: destroyed after the operation that uses it
  PjPtr op;
  bool crs_to_crs = false;  // op is a set of candidate operations chosen per point

  std::optional<Vec3> run(const Vec3& p, PJ_DIRECTION dir) const {
    proj_errno_reset(op.get());
    const PJ_COORD out = proj_trans(op.get(), dir, proj_coord(p.x(), p.y(), p.z(), 0.0));
    if (proj_errno(op.get()) != 0 || !std::isfinite(out.xyz.x) || !std::isfinite(out.xyz.y) ||
        !std::isfinite(out.xyz.z) || out.xyz.x == HUGE_VAL) {
      return std::nullopt;
    }
    return Vec3(out.xyz.x, out.xyz.y, out.xyz.z);
  }

  PjPtr lastUsed() const {
    PjPtr used(crs_to_crs ? proj_trans_get_last_used_operation(op.get()) : nullptr);
    return used ? std::move(used) : PjPtr(proj_clone(ctx.get(), op.get()));
  }
};

CrsTransform::CrsTransform(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

CrsTransform::CrsTransform(const std::string& from, const std::string& to,
                           const std::vector<std::string>& search_paths)
    : impl_(std::make_unique<Impl>()) {
  impl_->ctx = detail::makeContext(search_paths);
  PJ_CONTEXT* ctx = impl_->ctx.get();
  const PjPtr source = detail::createCrs(ctx, from);
  const PjPtr target = detail::createCrs(ctx, to);
  const PjPtr op(proj_create_crs_to_crs_from_pj(ctx, source.get(), target.get(), nullptr, nullptr));
  if (!op) {
    throw InputError("CRS '" + to + "'",
                     "PROJ has no transformation from '" + from + "': " + detail::lastError(ctx));
  }
  impl_->op.reset(proj_normalize_for_visualization(ctx, op.get()));
  impl_->crs_to_crs = true;
}

CrsTransform CrsTransform::pipeline(const std::string& operation,
                                    const std::vector<std::string>& search_paths) {
  auto impl = std::make_unique<Impl>();
  impl->ctx = detail::makeContext(search_paths);
  impl->op.reset(proj_create(impl->ctx.get(), operation.c_str()));
  if (!impl->op) {
    throw InputError("PROJ operation '" + operation + "'", detail::lastError(impl->ctx.get()));
  }
  return CrsTransform(std::move(impl));
}

CrsTransform::~CrsTransform() = default;
CrsTransform::CrsTransform(CrsTransform&&) noexcept = default;
CrsTransform& CrsTransform::operator=(CrsTransform&&) noexcept = default;

std::optional<Vec3> CrsTransform::forward(const Vec3& p) const {
  return impl_->run(p, PJ_FWD);
}
std::optional<Vec3> CrsTransform::inverse(const Vec3& p) const {
  return impl_->run(p, PJ_INV);
}

std::optional<Vec2> CrsTransform::forward(const Vec2& p) const {
  const auto r = forward(Vec3(p.x(), p.y(), 0.0));
  return r ? std::optional<Vec2>(r->head<2>()) : std::nullopt;
}

std::optional<Vec2> CrsTransform::inverse(const Vec2& p) const {
  const auto r = inverse(Vec3(p.x(), p.y(), 0.0));
  return r ? std::optional<Vec2>(r->head<2>()) : std::nullopt;
}

std::string CrsTransform::lastOperation() const {
  const PjPtr used = impl_->lastUsed();
  const char* name = used ? proj_get_name(used.get()) : nullptr;
  return name ? name : "";
}

bool CrsTransform::lastOperationIsBallpark() const {
  const PjPtr used = impl_->lastUsed();
  return used && proj_coordoperation_has_ballpark_transformation(impl_->ctx.get(), used.get());
}

}  // namespace ommgps::geo
