#include "ommgps/io/vector_writer.hpp"

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "geopackage_rows.hpp"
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
    case GeometryType::kNone:
      return wkbNone;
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

bool ofFieldType(FieldType t, const FieldValue& v) {
  switch (v.index()) {
    case 1:
      return t == FieldType::kReal;
    case 2:
      return t == FieldType::kInteger;
    case 3:
      return t == FieldType::kString || t == FieldType::kTime;
    default:
      return true;  // NULL
  }
}

// A value of another type than its field's, converted as OGRFeature::SetField converts it.
FieldValue converted(OGRFeature& f, int i, const FieldValue& v) {
  setField(f, i, v);
  if (f.IsFieldNull(i)) return std::monostate{};
  switch (f.GetFieldDefnRef(i)->GetType()) {
    case OFTReal:
      return f.GetFieldAsDouble(i);
    case OFTInteger:
      return std::int64_t{f.GetFieldAsInteger(i)};
    default:
      return std::string(f.GetFieldAsString(i));
  }
}

// GDAL's own connections to a GeoPackage being written do not sync: the file is a temporary
// until commit(), whose last SQLite commit (rows or R-trees) or an fsync makes it durable
// before the rename; layers created when their first row comes would otherwise cost a few
// syncs each. Nor do they load SpatiaLite, whose SQL functions creating tables does not use
// and which opens PROJ's database at every open (1 of the 2 ms of a reopen).
class GdalWritingOptions {
 public:
  explicit GdalWritingOptions(bool geopackage) {
    if (!geopackage) return;
    set("OGR_SQLITE_SYNCHRONOUS", "OFF");
    set("SPATIALITE_LOAD", "NO");
  }
  ~GdalWritingOptions() {  // the thread's own settings back, if it had any
    for (const auto& [key, value] : saved_) {
      CPLSetThreadLocalConfigOption(key, value ? value->c_str() : nullptr);
    }
  }
  GdalWritingOptions(const GdalWritingOptions&) = delete;
  GdalWritingOptions& operator=(const GdalWritingOptions&) = delete;

 private:
  void set(const char* key, const char* value) {
    const char* old = CPLGetThreadLocalConfigOption(key, nullptr);
    saved_.emplace_back(key, old ? std::optional<std::string>(old) : std::nullopt);
    CPLSetThreadLocalConfigOption(key, value);
  }
  std::vector<std::pair<const char*, std::optional<std::string>>> saved_;
};

void syncFile(const std::string& path, const std::string& name) {
  const int fd = ::open(path.c_str(), O_RDWR);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw std::runtime_error(name + ": cannot sync: " + why);
  }
  ::close(fd);
}
}  // namespace

// A GeoPackage layer. GDAL creates its table when its first row comes, or when the rows
// written since the last addLayer() are committed, as OGR's own row path would: the tables
// come in the same order into gpkg_contents, so GDAL lists the layers in the same order.
struct GeoPackageLayer {
  std::string name;
  GeometryType geometry;
  std::vector<FieldDef> fields;
  bool created = false;
  // Its fields as OGR defines them, for the rare value of another type than its field's.
  std::unique_ptr<OGRFeature> conversion;
};

struct VectorWriter::Impl {
  std::string path;
  AtomicOutput output;
  GDALDataset* dataset = nullptr;  // GeoPackage: open only while GDAL creates layers
  OGRSpatialReference srs;
  std::vector<OGRLayer*> layers;  // other drivers
  std::vector<bool> with_z;
  bool in_transaction = false;
  bool geopackage = false;
  std::vector<RtreeTable> packed_indexes;  // point layers, indexed once the file is closed
  // GeoPackage: rows go straight through SQLite, with GDAL's connection closed.
  std::vector<GeoPackageLayer> gpkg_layers;
  std::vector<GeoPackageRows::Table> tables;  // the created ones, as the row writer takes them
  bool rows_since_layer = false;              // where OGR's path has its transaction open
  std::unique_ptr<GeoPackageRows> rows;
  std::vector<FieldValue> row;  // a converted row, its storage reused

  bool hasZ(int index) const {
    return index >= 0 && index < static_cast<int>(with_z.size()) && with_z[index];
  }

  explicit Impl(const std::string& p) : path(p), output(p) {}
  ~Impl() {
    rows.reset();  // uncommitted: this session's rows rolled back, AtomicOutput removes the file
    if (dataset) GDALClose(dataset);
  }

  void closeDataset() {
    CPLErrorReset();
    GDALClose(dataset);
    dataset = nullptr;
    if (CPLGetLastErrorType() >= CE_Failure) {
      throw std::runtime_error(path + ": cannot finish: " + CPLGetLastErrorMsg());
    }
  }

  OGRLayer* createLayer(const std::string& name, GeometryType geometry,
                        const std::vector<FieldDef>& fields) {
    // GDAL would fill a point layer's R-tree row by row at close; commit() packs it instead.
    const bool packed =
        geopackage && (geometry == GeometryType::kPoint || geometry == GeometryType::kPoint25D);
    const char* no_index[] = {"SPATIAL_INDEX=NO", nullptr};
    OGRLayer* l =
        dataset->CreateLayer(name.c_str(), geometry == GeometryType::kNone ? nullptr : &srs,
                             ogrType(geometry), const_cast<char**>(packed ? no_index : nullptr));
    if (!l) throw InputError(path, "cannot create layer '" + name + "': " + CPLGetLastErrorMsg());
    if (packed) packed_indexes.push_back({l->GetName(), l->GetFIDColumn(), l->GetGeometryColumn()});
    for (const auto& f : fields) {
      OGRFieldDefn defn(f.name.c_str(), ogrType(f.type));
      if (l->CreateField(&defn) != OGRERR_NONE) {
        throw InputError(path, "cannot create field '" + f.name + "' of layer '" + name + "'");
      }
    }
    return l;
  }

  // GDAL's connection instead of the row writer's.
  void openDataset() {
    if (rows) {
      rows->finish();
      rows.reset();
    }
    if (dataset) return;
    const char* drivers[] = {"GPKG", nullptr};
    CPLErrorReset();
    const GdalWritingOptions options(true);
    dataset = GDALDataset::FromHandle(GDALOpenEx(
        output.tempPath().c_str(), GDAL_OF_VECTOR | GDAL_OF_UPDATE, drivers, nullptr, nullptr));
    if (!dataset) {
      throw std::runtime_error(path + ": cannot reopen to add a layer: " + CPLGetLastErrorMsg());
    }
  }

  void createInGdal(int index) {
    GeoPackageLayer& g = gpkg_layers[index];
    openDataset();
    OGRLayer* l = createLayer(g.name, g.geometry, g.fields);
    g.created = true;
    tables[index].name = l->GetName();
  }

  // The layers not created yet, in the order they were added (OGR's CommitTransaction).
  void createPending() {
    for (std::size_t i = 0; i < gpkg_layers.size(); ++i) {
      if (!gpkg_layers[i].created) createInGdal(static_cast<int>(i));
    }
  }

  GeoPackageRows& rowWriter(int index, std::size_t values) {
    if (index < 0 || index >= static_cast<int>(gpkg_layers.size())) {
      throw std::invalid_argument("no layer " + std::to_string(index) + " in " + path);
    }
    const GeoPackageLayer& g = gpkg_layers[index];
    if (values != g.fields.size()) {  // refused before it creates anything, as OGR's path
      throw std::invalid_argument("layer '" + g.name + "' of " + path + " needs " +
                                  std::to_string(g.fields.size()) + " values, got " +
                                  std::to_string(values));
    }
    rows_since_layer = true;
    if (!gpkg_layers[index].created) createInGdal(index);
    if (!rows) {
      if (dataset) closeDataset();  // the tables created, their bookkeeping written
      rows = std::make_unique<GeoPackageRows>(output.tempPath().string(), tables);
    }
    return *rows;
  }

  // The values as the row writer takes them: each NULL or of its field's type (rowWriter()
  // has checked their number).
  const std::vector<FieldValue>& typed(int index, const std::vector<FieldValue>& values) {
    const GeoPackageLayer& g = gpkg_layers[index];
    std::size_t i = 0;
    while (i < values.size() && i < g.fields.size() && ofFieldType(g.fields[i].type, values[i])) {
      ++i;
    }
    if (i >= values.size() || values.size() != g.fields.size()) return values;
    row = values;
    try {
      for (; i < values.size(); ++i) {
        if (!ofFieldType(g.fields[i].type, values[i])) {
          row[i] = converted(*g.conversion, static_cast<int>(i), values[i]);
        }
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ": layer '" + g.name + "', " + e.what());
    }
    return row;
  }

  int addGeoPackageLayer(const std::string& name, GeometryType geometry,
                         const std::vector<FieldDef>& fields) {
    if (rows_since_layer) createPending();  // OGR's path commits here
    rows_since_layer = false;
    auto* defn = new OGRFeatureDefn(name.c_str());
    defn->Reference();
    defn->SetGeomType(wkbNone);
    for (const auto& f : fields) {
      OGRFieldDefn field(f.name.c_str(), ogrType(f.type));
      defn->AddFieldDefn(&field);
    }
    gpkg_layers.push_back({name, geometry, fields, false, std::make_unique<OGRFeature>(defn)});
    defn->Release();
    tables.push_back({name, fields});
    return static_cast<int>(gpkg_layers.size()) - 1;
  }

  void commitGeoPackage() {
    createPending();
    if (rows) {
      rows->finish();
      rows.reset();
    }
    if (dataset) closeDataset();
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
  const GdalWritingOptions options(impl_->geopackage);
  impl_->dataset = drv->Create(impl_->output.tempPath().c_str(), 0, 0, 0, GDT_Unknown, nullptr);
  if (!impl_->dataset) {
    throw InputError(path, std::string("cannot be created: ") + CPLGetLastErrorMsg());
  }
}

VectorWriter::~VectorWriter() = default;

int VectorWriter::addLayer(const std::string& name, GeometryType geometry,
                           const std::vector<FieldDef>& fields) {
  impl_->with_z.push_back(geometry == GeometryType::kPoint25D ||
                          geometry == GeometryType::kLineString25D);
  if (impl_->geopackage) return impl_->addGeoPackageLayer(name, geometry, fields);
  impl_->endTransaction();  // some drivers cannot create layers inside a transaction
  impl_->layers.push_back(impl_->createLayer(name, geometry, fields));
  return static_cast<int>(impl_->layers.size()) - 1;
}

void VectorWriter::addPoint(int layer, const Vec3& p, const std::vector<FieldValue>& values) {
  if (impl_->geopackage) {
    return impl_->rowWriter(layer, values.size()).addPoint(layer, p, impl_->typed(layer, values));
  }
  auto point = std::make_unique<OGRPoint>(p.x(), p.y());
  if (impl_->hasZ(layer)) point->setZ(p.z());
  impl_->add(layer, values, std::move(point));
}

void VectorWriter::addRecord(int layer, const std::vector<FieldValue>& values) {
  if (impl_->geopackage) {
    return impl_->rowWriter(layer, values.size()).addRecord(layer, impl_->typed(layer, values));
  }
  impl_->add(layer, values, nullptr);
}

void VectorWriter::addLine(int layer, const std::vector<Vec3>& xyz,
                           const std::vector<FieldValue>& values) {
  if (impl_->geopackage) {
    return impl_->rowWriter(layer, values.size()).addLine(layer, xyz, impl_->typed(layer, values));
  }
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
  if (impl_->geopackage) {
    impl_->commitGeoPackage();
    const std::string temp = impl_->output.tempPath().string();
    if (impl_->packed_indexes.empty()) syncFile(temp, impl_->path);  // else their commit syncs
  } else {
    impl_->endTransaction();
    impl_->closeDataset();
  }
  buildPackedRtrees(impl_->output.tempPath().string(), impl_->packed_indexes);
  impl_->output.commit();
}

}  // namespace ommgps::io
