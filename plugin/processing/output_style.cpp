#include "processing/output_style.hpp"

#include <qgsprocessingcontext.h>
#include <qgsproviderregistry.h>
#include <qgsvectorlayer.h>

#include <QDomDocument>
#include <QFile>
#include <QFileInfo>

#include "processing/feedback_progress.hpp"

namespace ommgps::plugin {

namespace {

class StylePostProcessor : public QgsProcessingLayerPostProcessorInterface {
 public:
  explicit StylePostProcessor(OutputStyle style) : style_(style) {}
  void postProcessLayer(QgsMapLayer* layer, QgsProcessingContext&,
                        QgsProcessingFeedback* feedback) override {
    auto* vector = qobject_cast<QgsVectorLayer*>(layer);
    QString error;
    if (vector && !applyStyle(*vector, style_, &error)) FeedbackProgress(feedback).warn(error);
  }

 private:
  OutputStyle style_;
};

// Whether an OGR destination ("x.gpkg", "x.gpkg|layername=y") is a GeoPackage.
bool isGeoPackage(const QString& destination) {
  const QVariantMap parts =
      QgsProviderRegistry::instance()->decodeUri(QStringLiteral("ogr"), destination);
  return QFileInfo(parts.value(QStringLiteral("path")).toString())
             .suffix()
             .compare(QLatin1String("gpkg"), Qt::CaseInsensitive) == 0;
}

void saveIntoGeoPackage(const QString& destination, OutputStyle style,
                        const FeedbackProgress& progress) {
  QgsVectorLayer layer(destination, QStringLiteral("ommgps output"), QStringLiteral("ogr"));
  QString error;
  if (layer.isValid() && applyStyle(layer, style, &error)) {
    layer.saveStyleToDatabase(QStringLiteral("ommgps"), QObject::tr("OMMGPS default style"), true,
                              QString(), error);
  } else if (error.isEmpty()) {
    error = QObject::tr("cannot open %1").arg(destination);
  }
  if (!error.isEmpty()) {
    progress.warn(QObject::tr("the style was not saved into %1: %2").arg(destination, error));
  }
}

}  // namespace

QString styleResource(OutputStyle style) {
  static const char* const kNames[] = {"offset_route", "positions", "raw_fixes",
                                       "beacon_errors"};  // indexed by OutputStyle
  return QStringLiteral(":/ommgps/styles/%1.qml").arg(kNames[static_cast<int>(style)]);
}

bool applyStyle(QgsVectorLayer& layer, OutputStyle style, QString* error) {
  QFile file(styleResource(style));
  QDomDocument qml;
  QString message;
  bool ok = file.open(QIODevice::ReadOnly) && qml.setContent(&file, &message);
  if (ok) {
    ok = layer.importNamedStyle(qml, message, QgsMapLayer::Symbology);
  } else if (message.isEmpty()) {
    message = QObject::tr("style %1 not found").arg(styleResource(style));
  }
  if (ok) layer.triggerRepaint();
  if (!ok && error) *error = message;
  return ok;
}

void styleOutput(const QString& destination, OutputStyle style, QgsProcessingContext& context,
                 const FeedbackProgress& progress) {
  if (isGeoPackage(destination)) saveIntoGeoPackage(destination, style, progress);
  if (context.willLoadLayerOnCompletion(destination)) {
    context.layerToLoadOnCompletionDetails(destination)
        .setPostProcessor(new StylePostProcessor(style));
  }
}

}  // namespace ommgps::plugin
