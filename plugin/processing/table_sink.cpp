// libommgps first: Qt's `signals` macro would rewrite a gnss member of that name.
#include "ommgps/io/vector_writer.hpp"

#include "processing/table_sink.hpp"

#include <qgspoint.h>

#include <QFileInfo>

#include "processing/table_fields.hpp"

namespace ommgps::plugin {

namespace {

// Rows as QGIS features, one feature's storage reused.
class QgisRowSink : public RowSink {
 public:
  QgisRowSink(OutputSink sink, bool z) : sink_(std::move(sink)), feature_(sink_.fields()), z_(z) {}
  void add(const std::vector<io::FieldValue>& row, const std::optional<Vec3>& p) override {
    QgsGeometry geometry;  // none for a row without a point, or in a table without geometry
    if (p)
      geometry =
          QgsGeometry(z_ ? new QgsPoint(p->x(), p->y(), p->z()) : new QgsPoint(p->x(), p->y()));
    setTableRow(feature_, row, geometry);
    sink_.add(feature_);
  }
  QString finish() override { return sink_.finish(); }

 private:
  OutputSink sink_;
  QgsFeature feature_;
  bool z_;
};

// Rows through libommgps's GeoPackage writer into the file QGIS's sink created and
// registered (the sink itself stays empty and is closed first, then the file is replaced).
// Without finish() both discard: the writer its temporary, the sink the file it created.
class GeoPackageRowSink : public RowSink {
 public:
  GeoPackageRowSink(OutputSink sink, const QString& file, const std::vector<io::FieldDef>& fields,
                    const QgsCoordinateReferenceSystem& crs, io::GeometryType geometry)
      : sink_(std::move(sink)),
        writer_(file.toStdString(),
                (crs.authid().isEmpty() ? crs.toWkt() : crs.authid()).toStdString()),
        layer_(
            writer_.addLayer(QFileInfo(file).completeBaseName().toStdString(), geometry, fields)) {}
  void add(const std::vector<io::FieldValue>& row, const std::optional<Vec3>& p) override {
    if (p) {
      writer_.addPoint(layer_, *p, row);
    } else {
      writer_.addRecord(layer_, row);
    }
  }
  QString finish() override {
    const QString destination = sink_.finish();
    writer_.commit();
    return destination;
  }

 private:
  OutputSink sink_;
  io::VectorWriter writer_;
  int layer_;
};

}  // namespace

std::unique_ptr<RowSink> rowSink(OutputSink sink, const std::vector<io::FieldDef>& fields,
                                 const QgsCoordinateReferenceSystem& crs,
                                 io::GeometryType geometry) {
  const QString file = OutputSink::localFile(sink.destination());
  if (file == sink.destination() && file.endsWith(QLatin1String(".gpkg"), Qt::CaseInsensitive)) {
    return std::make_unique<GeoPackageRowSink>(std::move(sink), file, fields, crs, geometry);
  }
  return std::make_unique<QgisRowSink>(std::move(sink), geometry == io::GeometryType::kPoint25D);
}

void EpochTableSink::add(const engine::EpochSolution& epoch) {
  if (!table_.has_row(epoch)) return;
  io::fillRow(table_.columns(), epoch, row_);
  sink_->add(row_, table_.point(epoch));
}

}  // namespace ommgps::plugin
