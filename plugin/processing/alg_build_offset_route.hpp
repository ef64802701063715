#pragma once
// Processing algorithm "Build offset route": the route line R of ALGORITHMS.md section 1.3,
// the centre-line offset to the left of travel, one feature per segment with its 2D and 3D
// chainage and length (3D from an optional DTM, section 1.4 and Algorithm 2).

#include "processing/algorithm.hpp"

namespace ommgps::plugin {

class BuildOffsetRoute : public Algorithm {
 public:
  BuildOffsetRoute() : Algorithm(Group::kRoute) {}

  QString name() const override;
  QString displayName() const override;
  QStringList tags() const override;
  QgsProcessingAlgorithm* createInstance() const override;
  void initAlgorithm(const QVariantMap& configuration) override;

 protected:
  QString helpSummary() const override;
  QVariantMap run(const QVariantMap& parameters, QgsProcessingContext& context,
                  QgsProcessingFeedback* feedback) override;
};

}  // namespace ommgps::plugin
