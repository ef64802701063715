#include "ommgps/io/vector_writer.hpp"

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <limits>
#include <mutex>
#include <stdexcept>

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/atomic_output.hpp"
#include "ommgps/io/geopackage_rtree.hpp"

namespace ommgps::io {
namespace {
OGRFieldType ogrType(FieldType t) {
  switch (t) {
    case FieldType::kReal:
      return OFTReal;
    case FieldType::kInteger:  // 32 bits: GDAL 3.6 formats every Integer64 as text to bind it
      return OFTInteger;
    case FieldType::kString:
    case FieldType::kTime:  // GPS time is not UTC: ISO text keeps readers from converting it
      return OFTString;
  }
  return OFTString;
}

OGRwkbGeometryType ogrType(GeometryType g) {
  switch (g) {
    case GeometryType::kPoint:
      return wkbPoint;
    case GeometryType::kLineString:
      return wkbLineString;
    case GeometryType::kPoint25D:
      return wkbPoint25D;
    case GeometryType::kLineString25D:
      return wkbLineString25D;
  }
  return wkbUnknown;
}

void setField(OGRFeature& f, int i, const FieldValue& v) {
  if (const auto* d = std::get_if<double>(&v)) {
    f.SetField(i, *d);
  } else if (const auto* n = std::get_if<std::int64_t>(&v)) {
    if (*n < std::numeric_limits<int>::min() || *n > std::numeric_limits<int>::max()) {
      throw std::invalid_argument(std::string("field '") + f.GetFieldDefnRef(i)->GetNameRef() +
                                  "': " + std::to_string(*n) + " does not fit 32 bits");
    }
    f.SetField(i, static_cast<int>(*n));
  } else if (const auto* s = std::get_if<std::string>(&v)) {
    f.SetField(i, s->c_str());
  } else {
    f.SetFieldNull(i);
  }
}
}  // namespace

struct VectorWriter::Impl {
  std::string path;
  AtomicOutput output;
  GDALDataset* dataset = nullptr;
  OGRSpatialReference srs;
  std::vector<OGRLayer*> layers;
  std::vector<bool> with_z;
  bool in_transaction = false;
  bool geopackage = false;
  std::vector<RtreeTable> packed_indexes;  // point layers, indexed once the file is closed

  bool hasZ(int index) const {
    return index >= 0 && index < static_cast<int>(with_z.size()) && with_z[index];
  }

  explicit Impl(const std::string& p) : path(p), output(p) {}
  ~Impl() {
    if (dataset) GDALClose(dataset);  // uncommitted: AtomicOutput then removes the file
  }

  OGRLayer* layer(int index, std::size_t values) {
    if (index < 0 || index >= static_cast<int>(layers.size())) {
      throw std::invalid_argument("no layer " + std::to_string(index) + " in " + path);
    }
    OGRLayer* l = layers[index];
    if (static_cast<int>(values) != l->GetLayerDefn()->GetFieldCount()) {
      throw std::invalid_argument("layer '" + std::string(l->GetName()) + "' of " + path +
                                  " needs " + std::to_string(l->GetLayerDefn()->GetFieldCount()) +
                                  " values, got " + std::to_string(values));
    }
    // One transaction for all features: GeoPackage inserts are slow one by one.
    if (!in_transaction) in_transaction = dataset->StartTransaction() == OGRERR_NONE;
    return l;
  }

  void add(int index, const std::vector<FieldValue>& values,
           std::unique_ptr<OGRGeometry> geometry) {
    OGRLayer* l = layer(index, values.size());
    OGRFeature f(l->GetLayerDefn());
    for (std::size_t i = 0; i < values.size(); ++i) setField(f, static_cast<int>(i), values[i]);
    f.SetGeometryDirectly(geometry.release());
    if (l->CreateFeature(&f) != OGRERR_NONE) {
      throw std::runtime_error(path + ": cannot write a feature to layer '" + l->GetName() +
                               "': " + CPLGetLastErrorMsg());
    }
  }

  void endTransaction() {
    if (in_transaction && dataset->CommitTransaction() != OGRERR_NONE) {
      throw std::runtime_error(path + ": cannot commit: " + CPLGetLastErrorMsg());
    }
    in_transaction = false;
  }
};

VectorWriter::VectorWriter(const std::string& path, const std::string& crs,
                           const std::string& driver)
    : impl_(std::make_unique<Impl>(path)) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(driver.c_str());
  if (!drv) throw InputError(path, "GDAL has no vector driver '" + driver + "'");
  impl_->srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  if (impl_->srs.SetFromUserInput(crs.c_str()) != OGRERR_NONE) {
    throw InputError(path, "unknown output CRS '" + crs.substr(0, 60) + "'");
  }
  impl_->geopackage = driver == "GPKG";
  CPLErrorReset();
  impl_->dataset = drv->Create(impl_->output.tempPath().c_str(), 0, 0, 0, GDT_Unknown, nullptr);
  if (!impl_->dataset) {
    throw InputError(path, std::string("cannot be created: ") + CPLGetLastErrorMsg());
  }
}

VectorWriter::~VectorWriter() = default;

int VectorWriter::addLayer(const std::string& name, GeometryType geometry,
                           const std::vector<FieldDef>& fields) {
  impl_->endTransaction();  // some drivers cannot create layers inside a transaction
  // GDAL would fill a point layer's R-tree row by row at close; commit() packs it instead.
  const bool packed = impl_->geopackage &&
                      (geometry == GeometryType::kPoint || geometry == GeometryType::kPoint25D);
  const char* no_index[] = {"SPATIAL_INDEX=NO", nullptr};
  OGRLayer* l = impl_->dataset->CreateLayer(name.c_str(), &impl_->srs, ogrType(geometry),
                                            const_cast<char**>(packed ? no_index : nullptr));
  if (!l) {
    throw InputError(impl_->path, "cannot create layer '" + name + "': " + CPLGetLastErrorMsg());
  }
  if (packed)
    impl_->packed_indexes.push_back({l->GetName(), l->GetFIDColumn(), l->GetGeometryColumn()});
  for (const auto& f : fields) {
    OGRFieldDefn defn(f.name.c_str(), ogrType(f.type));
    if (l->CreateField(&defn) != OGRERR_NONE) {
      throw InputError(impl_->path, "cannot create field '" + f.name + "' of layer '" + name + "'");
    }
  }
  impl_->layers.push_back(l);
  impl_->with_z.push_back(geometry == GeometryType::kPoint25D ||
                          geometry == GeometryType::kLineString25D);
  return static_cast<int>(impl_->layers.size()) - 1;
}

void VectorWriter::addPoint(int layer, const Vec3& p, const std::vector<FieldValue>& values) {
  auto point = std::make_unique<OGRPoint>(p.x(), p.y());
  if (impl_->hasZ(layer)) point->setZ(p.z());
  impl_->add(layer, values, std::move(point));
}

void VectorWriter::addRecord(int layer, const std::vector<FieldValue>& values) {
  impl_->add(layer, values, nullptr);
}

void VectorWriter::addLine(int layer, const std::vector<Vec3>& xyz,
                           const std::vector<FieldValue>& values) {
  const bool z = impl_->hasZ(layer);
  auto line = std::make_unique<OGRLineString>();
  for (const auto& p : xyz) {
    if (z) {
      line->addPoint(p.x(), p.y(), p.z());
    } else {
      line->addPoint(p.x(), p.y());
    }
  }
  impl_->add(layer, values, std::move(line));
}

void VectorWriter::commit() {
  impl_->endTransaction();
  CPLErrorReset();
  GDALClose(impl_->dataset);
  impl_->dataset = nullptr;
  if (CPLGetLastErrorType() >= CE_Failure) {
    throw std::runtime_error(impl_->path + ": cannot finish: " + CPLGetLastErrorMsg());
  }
  buildPackedRtrees(impl_->output.tempPath().string(), impl_->packed_indexes);
  impl_->output.commit();
}

}  // namespace ommgps::io
