// libommgps first: Qt's `signals` keyword macro would rewrite a gnss member of that name.
#include "ommgps/core/input_error.hpp"
#include "ommgps/io/run_parameters.hpp"
#include "ommgps/pipeline/spp_run.hpp"

#include "processing/algorithm.hpp"
#include "processing/algorithms.hpp"

#include <qgscoordinatetransform.h>
#include <qgspoint.h>
#include <qgsprocessingoutputs.h>
#include <qgsprocessingparameters.h>
#include <qgsrasterlayer.h>

#include <cmath>

#include "processing/feedback_progress.hpp"
#include "processing/raster_layer.hpp"
#include "processing/run_parameter_inputs.hpp"

namespace ommgps::plugin {

namespace {

// The registry parameters SPP uses: the spp group and, of the height group, the aid's.
bool sppParameter(const io::ParameterInfo& p) {
  return p.group == "spp" || p.name == "antenna_height_m" || p.name == "sigma_h_m";
}

QgsFields sppFields() {
  QgsFields f;
  f.append(QgsField(QStringLiteral("time"), QVariant::String));  // ISO, GPS time
  f.append(QgsField(QStringLiteral("status"), QVariant::String));
  f.append(QgsField(QStringLiteral("nsat"), QVariant::Int));
  for (const char* name : {"pdop", "hdop", "vdop", "h"}) {
    f.append(QgsField(QString::fromLatin1(name), QVariant::Double));
  }
  f.append(QgsField(QStringLiteral("height_aided"), QVariant::Int));
  return f;
}

QVariant number(double v) {
  return std::isfinite(v) ? QVariant(v) : QVariant();
}

// Processing algorithm "Compute GPS positions": libommgps's height-aided single point
// positioning of a RINEX file (pipeline::SppRun, the loop of `ommgps spp`) into a point layer.
class ComputeGpsPositions : public Algorithm {
 public:
  ComputeGpsPositions()
      : Algorithm({Group::kPositioning, "computegpspositions",
                   QT_TRANSLATE_NOOP("ommgps", "Compute GPS positions"),
                   QT_TRANSLATE_NOOP("ommgps",
                                     "spp,single point positioning,rinex,gps,gnss,"
                                     "height aiding,dop,ommgps")}) {}
  QgsProcessingAlgorithm* createInstance() const override { return new ComputeGpsPositions; }
  void initAlgorithm(const QVariantMap& configuration) override;

 protected:
  QString helpSummary() const override;
  QVariantMap run(const QVariantMap& parameters, QgsProcessingContext& context,
                  QgsProcessingFeedback* feedback) override;
};

}  // namespace

QString ComputeGpsPositions::helpSummary() const {
  return QObject::tr(
      "<p>Single point positioning of every epoch of a RINEX observation file with the "
      "broadcast ephemerides, as <code>ommgps spp</code>: where a DTM is given, its height "
      "(plus the geoid undulation and the antenna height) is an extra least-squares equation, "
      "the height aiding of the paper. One point per epoch with its satellites, DOPs and "
      "status; a failed epoch has no geometry and the reason in status. Parameters of the "
      "solver are named as in Match trip (SPP_SYSTEMS, SPP_ELEVATION_MASK_DEG ...).</p>");
}

void ComputeGpsPositions::initAlgorithm(const QVariantMap&) {
  addDocumented(new QgsProcessingParameterFile(
                    QStringLiteral("OBSERVATIONS"), QObject::tr("RINEX observations"),
                    QgsProcessingParameterFile::File, QString(), QVariant(), false,
                    QObject::tr("RINEX observations (*.obs *.rnx *.crx *.*o *.*d *.gz);;All "
                                "files (*)")),
                QObject::tr("RINEX 2/3 observation file (plain, gzip or Hatanaka)."));
  addDocumented(new QgsProcessingParameterMultipleLayers(QStringLiteral("NAVIGATION"),
                                                         QObject::tr("RINEX navigation files"),
                                                         QgsProcessing::TypeFile),
                QObject::tr("Broadcast ephemerides; several files are merged."));
  addDtmParameter(
      QObject::tr("Optional terrain raster for the height aid, queried in its own "
                  "CRS; without it the solution is unaided."));
  addDocumented(new QgsProcessingParameterNumber(QStringLiteral("GEOID_UNDULATION"),
                                                 QObject::tr("Geoid undulation N (m)"),
                                                 QgsProcessingParameterNumber::Double, 0.0),
                QObject::tr("Added to DTM heights to make them ellipsoidal; 0 for an "
                            "ellipsoidal DTM."),
                true);
  const io::ParameterRegistry registry;
  for (RunParameterInput& input : runParameterInputs(registry, sppParameter)) {
    QgsProcessingParameterDefinition* d = input.definition.release();
    addDocumented(d, d->help(), input.advanced);
  }
  addDocumented(new QgsProcessingParameterCrs(QStringLiteral("OUTPUT_CRS"),
                                              QObject::tr("Output CRS"), QVariant(), true),
                QObject::tr("CRS of the points; empty: the DTM's, or EPSG:4326 without one. Z "
                            "is the ellipsoidal height."));
  addDocumented(
      new QgsProcessingParameterFeatureSink(QStringLiteral("OUTPUT"), QObject::tr("GPS positions"),
                                            QgsProcessing::TypeVectorPoint),
      QObject::tr("Fields time, status, nsat, pdop, hdop, vdop, h, height_aided."));
  addOutput(new QgsProcessingOutputNumber(QStringLiteral("EPOCHS"), QObject::tr("Epochs")));
  addOutput(new QgsProcessingOutputNumber(QStringLiteral("SOLVED"),
                                          QObject::tr("Epochs with a position")));
}

QVariantMap ComputeGpsPositions::run(const QVariantMap& parameters, QgsProcessingContext& context,
                                     QgsProcessingFeedback* feedback) {
  FeedbackProgress progress(feedback);
  const io::ParameterRegistry registry;
  const io::RunParameters params = runParametersFrom(registry, parameters, *this, context);
  pipeline::SppRunOptions o;
  o.observations =
      parameterAsFile(parameters, QStringLiteral("OBSERVATIONS"), context).toStdString();
  for (const QString& nav :
       parameterAsFileList(parameters, QStringLiteral("NAVIGATION"), context)) {
    if (!nav.isEmpty()) o.navigation.push_back(nav.toStdString());
  }
  if (o.observations.empty()) throw InputError("parameter OBSERVATIONS", "missing: a RINEX file");
  if (o.navigation.empty()) throw InputError("parameter NAVIGATION", "missing: RINEX navigation");
  o.spp = params.engine.spp;
  QgsCoordinateReferenceSystem crs =
      parameterAsCrs(parameters, QStringLiteral("OUTPUT_CRS"), context);
  if (const QgsRasterLayer* dtm =
          parameterAsRasterLayer(parameters, QStringLiteral("DTM"), context)) {
    o.dtm = gdalSource(*dtm);
    o.dtm_crs = dtm->crs().toWkt(QgsCoordinateReferenceSystem::WKT_PREFERRED_GDAL).toStdString();
    o.geoid_m = parameterAsDouble(parameters, QStringLiteral("GEOID_UNDULATION"), context);
    o.antenna_height_m = params.engine.height.antenna_height_m;
    o.sigma_h_m = params.engine.height.sigma_h_m;
    if (!crs.isValid()) crs = dtm->crs();
  }
  if (!crs.isValid()) crs = QgsCoordinateReferenceSystem(QStringLiteral("EPSG:4326"));
  const QgsCoordinateTransform to_output(QgsCoordinateReferenceSystem(QStringLiteral("EPSG:4979")),
                                         crs, context.transformContext());
  const QgsFields fields = sppFields();
  QgsFeatureList features;  // written once the run has finished: a cancel writes nothing
  pipeline::SppRun spp(o);
  const pipeline::SppRunSummary summary =
      spp.run([&](const GpsTime& t, const gnss::SppSolution& s) {
        if (progress.canceled()) return false;
        // The share of the file read: counting epochs first would read the file twice.
        progress.step(std::lround(1000.0 * spp.observations().fractionRead()), 1000);
        QgsFeature f(fields);
        const Geodetic g = ecefToGeodetic(s.position);
        QgsAttributes a;
        a << QString::fromStdString(t.iso())
          << (s.ok() ? QStringLiteral("ok") : QString::fromStdString(s.reason)) << s.nsat
          << number(s.dop.pdop) << number(s.dop.hdop) << number(s.dop.vdop)
          << (s.ok() ? number(g.h) : QVariant()) << int(s.height_aided);
        f.setAttributes(a);
        if (s.ok()) {
          QgsPoint p(g.lon * kRadToDeg, g.lat * kRadToDeg, g.h);
          p.transform(to_output);
          f.setGeometry(QgsGeometry(p.clone()));
        }
        features << f;
        return true;
      });
  if (summary.cancelled)
    throw QgsProcessingException(QObject::tr("canceled by the user: nothing written"));
  OutputSink sink =
      createSink(parameters, QStringLiteral("OUTPUT"), context, fields, QgsWkbTypes::PointZ, crs);
  for (QgsFeature& f : features) sink.add(f);
  return {{QStringLiteral("OUTPUT"), sink.finish()},
          {QStringLiteral("EPOCHS"), static_cast<qlonglong>(summary.epochs)},
          {QStringLiteral("SOLVED"), static_cast<qlonglong>(summary.solved)}};
}

QgsProcessingAlgorithm* newComputeGpsPositions() {
  return new ComputeGpsPositions;
}

}  // namespace ommgps::plugin
