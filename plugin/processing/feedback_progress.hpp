#pragma once
// QgsProcessingFeedback as libommgps sees it: a fraction of work done, and a question "stop
// now?" asked between units of work. A cancel becomes a QgsProcessingException, so the
// algorithm unwinds at once and QGIS reports it as canceled, with no partial output.

#include <QString>

class QgsProcessingFeedback;

namespace ommgps::plugin {

class FeedbackProgress {
 public:
  // feedback may be null (QGIS allows it): then nothing is reported and nothing cancels.
  explicit FeedbackProgress(QgsProcessingFeedback* feedback) : feedback_(feedback) {}

  // Reports done/total of the current stage; throws if the user has canceled.
  void step(long done, long total);
  // Reports a fraction done (0 to 1) of the current stage, at most once per 0.1 %: it is
  // called once per epoch. Does not cancel (see canceled()).
  void fraction(double done);
  // Throws QgsProcessingException("canceled") if the user has canceled.
  void throwIfCanceled() const;
  void info(const QString& message) const;
  void warn(const QString& message) const;
  bool canceled() const;

 private:
  QgsProcessingFeedback* feedback_;
  double reported_percent_ = -1.0;
};

}  // namespace ommgps::plugin
