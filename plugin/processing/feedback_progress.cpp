#include "processing/feedback_progress.hpp"

#include <qgsexception.h>
#include <qgsprocessingfeedback.h>

#include <QObject>
#include <cmath>

namespace ommgps::plugin {

void FeedbackProgress::step(long done, long total) {
  throwIfCanceled();
  if (feedback_ && total > 0) feedback_->setProgress(100.0 * double(done) / double(total));
}

void FeedbackProgress::fraction(double done) {
  const double percent = 100.0 * done;
  if (!feedback_ || std::fabs(percent - reported_percent_) < 0.1) return;
  reported_percent_ = percent;
  feedback_->setProgress(percent);
}

bool FeedbackProgress::canceled() const {
  return feedback_ && feedback_->isCanceled();
}

void FeedbackProgress::throwIfCanceled() const {
  if (canceled()) throw QgsProcessingException(QObject::tr("canceled by the user"));
}

void FeedbackProgress::info(const QString& message) const {
  if (feedback_) feedback_->pushInfo(message);
}

void FeedbackProgress::warn(const QString& message) const {
  if (feedback_) feedback_->pushWarning(message);
}

}  // namespace ommgps::plugin
