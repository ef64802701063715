#include "ommgps/io/fix_layer_reader.hpp"

#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <cmath>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/input_error.hpp"

namespace ommgps::io {

struct FixLayerReader::Impl {
  std::string path;
  std::string source;  // "layer 'x' of path", for messages
  GDALDatasetH ds = nullptr;
  OGRLayerH layer = nullptr;
  OGRCoordinateTransformationH to_wgs84 = nullptr;
  int time_field = -1, nsat_field = -1, hdop_field = -1, pdop_field = -1;
  std::optional<GpsTime> last;
  DefectTally defects;

  ~Impl() {
    if (to_wgs84) OCTDestroyCoordinateTransformation(to_wgs84);
    if (ds) GDALClose(ds);
  }

  std::optional<GpsTime> timeOf(OGRFeatureH f) const {
    if (!OGR_F_IsFieldSetAndNotNull(f, time_field)) return std::nullopt;
    const OGRFieldDefnH def = OGR_F_GetFieldDefnRef(f, time_field);
    const OGRFieldType type = OGR_Fld_GetType(def);
    if (type == OFTString) return GpsTime::parseIso(OGR_F_GetFieldAsString(f, time_field));
    if (type == OFTInteger || type == OFTInteger64 || type == OFTReal) {  // POSIX seconds
      const double posix = OGR_F_GetFieldAsDouble(f, time_field);
      if (!std::isfinite(posix) || posix < GpsTime::kEpochPosix) return std::nullopt;
      return GpsTime::fromPosix(posix);
    }
    int y, mo, d, h, mi, tz;
    float s;
    if (!OGR_F_GetFieldAsDateTimeEx(f, time_field, &y, &mo, &d, &h, &mi, &s, &tz))
      return std::nullopt;
    const CalendarTime c{y, mo, d, h, mi, static_cast<double>(s)};
    // OGR's zone flag: 100 is UTC, 100 + n quarter hours east; 0 or 1 unknown or local time,
    // taken as GPS time like a zone-less ISO text.
    if (tz >= 100) return GpsTime::fromUtc(c) - (tz - 100) * 900.0;
    return GpsTime::fromCalendar(c);
  }
};

namespace {

OGRLayerH pointLayer(GDALDatasetH ds, const std::string& path) {
  if (OGRLayerH gpx = GDALDatasetGetLayerByName(ds, "track_points")) return gpx;
  for (int i = 0; i < GDALDatasetGetLayerCount(ds); ++i) {
    OGRLayerH l = GDALDatasetGetLayer(ds, i);
    if (wkbFlatten(OGR_L_GetGeomType(l)) == wkbPoint) return l;
  }
  throw InputError(path, "no point layer: expected fixes as points with a time field");
}

}  // namespace

FixLayerReader::FixLayerReader(const std::string& path, const std::string& time_field)
    : impl_(std::make_unique<Impl>()) {
  GDALAllRegister();
  impl_->path = path;
  requireFile(path);
  impl_->ds =
      GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  if (!impl_->ds) throw InputError(path, "not a vector file GDAL/OGR can read");
  impl_->layer = pointLayer(impl_->ds, path);
  impl_->source = "layer '" + std::string(OGR_L_GetName(impl_->layer)) + "' of " + path;
  const OGRFeatureDefnH defn = OGR_L_GetLayerDefn(impl_->layer);
  impl_->time_field = OGR_FD_GetFieldIndex(defn, time_field.c_str());
  if (impl_->time_field < 0) {
    throw InputError(impl_->source, "no field '" + time_field + "': expected the fix times there");
  }
  impl_->nsat_field = OGR_FD_GetFieldIndex(defn, "sat");  // GPX's satellite count
  if (impl_->nsat_field < 0) impl_->nsat_field = OGR_FD_GetFieldIndex(defn, "nsat");
  impl_->hdop_field = OGR_FD_GetFieldIndex(defn, "hdop");
  impl_->pdop_field = OGR_FD_GetFieldIndex(defn, "pdop");
  OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(impl_->layer);
  if (!srs)
    throw InputError(impl_->source, "the layer has no CRS: expected one to locate the fixes");
  OGRSpatialReferenceH wgs84 = OSRNewSpatialReference(nullptr);
  OSRSetWellKnownGeogCS(wgs84, "WGS84");
  OSRSetAxisMappingStrategy(wgs84, OAMS_TRADITIONAL_GIS_ORDER);
  impl_->to_wgs84 = OCTNewCoordinateTransformation(srs, wgs84);
  OSRDestroySpatialReference(wgs84);
  if (!impl_->to_wgs84) throw InputError(impl_->source, "its CRS cannot be transformed to WGS84");
  OGR_L_ResetReading(impl_->layer);
}

FixLayerReader::~FixLayerReader() = default;
FixLayerReader::FixLayerReader(FixLayerReader&&) noexcept = default;

const DefectTally& FixLayerReader::defects() const {
  return impl_->defects;
}

bool FixLayerReader::next(gnss::PositionFix& out) {
  Impl& m = *impl_;
  while (OGRFeatureH f = OGR_L_GetNextFeature(m.layer)) {
    const long fid = static_cast<long>(OGR_F_GetFID(f));
    const auto t = m.timeOf(f);
    OGRGeometryH g = OGR_F_GetGeometryRef(f);
    double x = 0, y = 0, z = 0;
    const bool located = g && !OGR_G_IsEmpty(g) && wkbFlatten(OGR_G_GetGeometryType(g)) == wkbPoint;
    if (located) {
      x = OGR_G_GetX(g, 0), y = OGR_G_GetY(g, 0);
    }
    const double nsat = m.nsat_field >= 0 && OGR_F_IsFieldSetAndNotNull(f, m.nsat_field)
                            ? OGR_F_GetFieldAsDouble(f, m.nsat_field)
                            : -1.0;
    const double hdop = m.hdop_field >= 0 && OGR_F_IsFieldSetAndNotNull(f, m.hdop_field)
                            ? OGR_F_GetFieldAsDouble(f, m.hdop_field)
                            : NAN;
    const double pdop = m.pdop_field >= 0 && OGR_F_IsFieldSetAndNotNull(f, m.pdop_field)
                            ? OGR_F_GetFieldAsDouble(f, m.pdop_field)
                            : NAN;
    OGR_F_Destroy(f);
    if (!t) {
      m.defects.add("feature without a valid time", fid);
      continue;
    }
    if (!located || !OCTTransform(m.to_wgs84, 1, &x, &y, &z)) {
      m.defects.add("feature without a usable point", fid);
      continue;
    }
    if (m.last && *t <= *m.last) {
      m.defects.add("repeated or earlier time", fid);
      continue;
    }
    m.last = *t;
    out.time = *t;
    out.lon = x * kDegToRad;
    out.lat = y * kDegToRad;
    // GPX <ele> and most point Z values are heights above sea level, not ellipsoidal:
    // leave the height to the DTM.
    out.height.reset();
    out.nsat = static_cast<int>(nsat);
    out.hdop = hdop;
    out.pdop = pdop;
    out.line = fid;
    return true;
  }
  return false;
}

}  // namespace ommgps::io
