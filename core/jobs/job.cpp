#include "core/jobs/job.hpp"

#include "core/common/error.hpp"

namespace dynalabel::jobs {

void JobContext::report(const std::string& stage, std::size_t done, std::size_t total,
                        const std::string& message) const {
  if (!on_progress_) return;
  const std::lock_guard<std::mutex> lock(*progress_mutex_);
  on_progress_({stage, done, total, message});
}

void JobContext::throwIfCancelled() const {
  if (cancel_.cancelled()) throw Cancelled();
}

}  // namespace dynalabel::jobs
