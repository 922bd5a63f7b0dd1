#include "core/pipeline/residual_poses.hpp"

namespace dynalabel::pipeline {

ResidualPoses::ResidualPoses(const Sequence& given, const std::vector<int>& offsets,
                             const std::string& refine_poses, const jobs::JobContext& context)
    : given_(given) {
  registration::checkRefinementMode(refine_poses);  // also where nothing is refined
  // A single-scan model reads no poses; a sequence without any is refused by the residuals.
  if (offsets.empty() || given.trajectory().empty() || refine_poses == "never") return;
  registration::RefinementReport report;
  if (auto better = registration::refineTrajectoryInMode(given, refine_poses, report, context))
    refined_ = std::make_unique<SequenceWithTrajectory>(given, std::move(*better));
  summary_ = report.summary();
}

const Sequence& ResidualPoses::sequence() const {
  return refined_ ? static_cast<const Sequence&>(*refined_) : given_;
}

}  // namespace dynalabel::pipeline
