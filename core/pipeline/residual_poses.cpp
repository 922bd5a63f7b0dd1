#include "core/pipeline/residual_poses.hpp"

#include "core/common/error.hpp"

namespace dynalabel::pipeline {

ResidualPoses::ResidualPoses(const Sequence& given, const std::vector<int>& offsets,
                             const std::string& refine_poses, const jobs::JobContext& context)
    : given_(given) {
  if (!registration::isRefinementMode(refine_poses))
    fail("refine_poses must be auto, always or never, not '" + refine_poses + "'");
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
