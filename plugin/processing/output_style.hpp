#pragma once
// The QML styles of the plugin's outputs (ui/styles/, compiled in). An output is styled
// twice over: in the desktop a layer post-processor applies the style when QGIS loads the
// result, and a GeoPackage output also gets it saved as its default style (the layer_styles
// table, as QgsVectorLayer::saveStyleToDatabase writes it), so results made headless
// (qgis_process, batch) open styled as well.

#include <QString>

class QgsProcessingContext;
class QgsVectorLayer;

namespace ommgps::plugin {

class FeedbackProgress;

enum class OutputStyle {  // in the order of the resource table in output_style.cpp
  kOffsetRoute,           // the route line with its direction of travel
  kPositions,             // matched positions, categorised by field "source": gps / odometer / none
  kRawFixes,              // raw GPS fixes, categorised by field "accepted": 1 / 0
  kBeaconErrors,          // beacon accuracy, graduated by field "error_m" (m)
};

QString styleResource(OutputStyle style);  // ":/ommgps/styles/<name>.qml"

// Applies the style to the layer; false (and the reason in *error) if it cannot.
bool applyStyle(QgsVectorLayer& layer, OutputStyle style, QString* error = nullptr);

// For a finished output (the sink closed): saves the style into a GeoPackage destination and
// has QGIS apply it if it loads the layer. A style that cannot be saved is a warning only.
void styleOutput(const QString& destination, OutputStyle style, QgsProcessingContext& context,
                 const FeedbackProgress& progress);

}  // namespace ommgps::plugin
