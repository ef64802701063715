#pragma once
// The base of every OMMGPS Processing algorithm, so that what all of them share is written
// once: the error boundary (run() may throw anything; QGIS only ever sees a
// QgsProcessingException with its message), the icon, and the short help, assembled from
// the algorithm's summary, each parameter's own help text and the paper it implements.

#include <qgsprocessingalgorithm.h>

#include <memory>

#include "processing/output_sink.hpp"

namespace ommgps::plugin {

// The toolbox groups of the provider (in the order of the name table in algorithm.cpp).
enum class Group { kRoute, kPositioning, kEvaluation, kSimulation };

// What identifies an algorithm in the toolbox. Strings are static (literals); display names
// and tags are marked with QT_TRANSLATE_NOOP("ommgps", ...) and translated when shown.
struct AlgorithmIdentity {
  Group group;
  const char* name;          // the id after "ommgps:"
  const char* display_name;  // e.g. "Build offset route"
  const char* tags;          // comma separated
};

class Algorithm : public QgsProcessingAlgorithm {
 public:
  explicit Algorithm(const AlgorithmIdentity& identity) : identity_(identity) {}

  QString name() const final;
  QString displayName() const final;
  QStringList tags() const final;
  QString group() const final;
  QString groupId() const final;
  QIcon icon() const override;
  QString svgIconPath() const override;
  QString shortHelpString() const final;

 protected:
  // One or two HTML paragraphs: what the algorithm does and which part of the method.
  virtual QString helpSummary() const = 0;
  // The work. Throws on any failure (QgsProcessingException, ommgps::InputError, ...).
  virtual QVariantMap run(const QVariantMap& parameters, QgsProcessingContext& context,
                          QgsProcessingFeedback* feedback) = 0;

  // Adds a parameter with its help text (shown in the short help) and flags.
  void addDocumented(QgsProcessingParameterDefinition* parameter, const QString& help,
                     bool advanced = false);

  // The route centre-line every trip algorithm starts from: INPUT (line layer, help text
  // given) and REVERSE (travel against the digitised direction); read with readRouteLine().
  // optional: INPUT may be left empty (an algorithm that can do without the route).
  void addRouteParameters(const QString& input_help, bool optional = false);
  // DTM: an optional raster layer of ground heights (help text given).
  void addDtmParameter(const QString& help);

  // The feature source of parameter `name`; throws QGIS's message if it is invalid.
  std::unique_ptr<QgsProcessingFeatureSource> requiredSource(const QVariantMap& parameters,
                                                             const QString& name,
                                                             QgsProcessingContext& context) const;
  // The feature sink of parameter `name`; throws QGIS's message if it cannot be created.
  OutputSink createSink(const QVariantMap& parameters, const QString& name,
                        QgsProcessingContext& context, const QgsFields& fields,
                        QgsWkbTypes::Type geometry, const QgsCoordinateReferenceSystem& crs) const;

 private:
  QVariantMap processAlgorithm(const QVariantMap& parameters, QgsProcessingContext& context,
                               QgsProcessingFeedback* feedback) final;

  AlgorithmIdentity identity_;
};

}  // namespace ommgps::plugin
