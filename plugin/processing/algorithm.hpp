#pragma once
// The base of every OMMGPS Processing algorithm, so that what all of them share is written
// once: the error boundary (run() may throw anything; QGIS only ever sees a
// QgsProcessingException with its message), the icon, and the short help, assembled from
// the algorithm's summary, each parameter's own help text and the paper it implements.

#include <qgsprocessingalgorithm.h>

namespace ommgps::plugin {

class Algorithm : public QgsProcessingAlgorithm {
 public:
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

 private:
  QVariantMap processAlgorithm(const QVariantMap& parameters, QgsProcessingContext& context,
                               QgsProcessingFeedback* feedback) final;
};

}  // namespace ommgps::plugin
