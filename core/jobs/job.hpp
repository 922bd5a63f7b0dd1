#pragma once
// Long-running work (labelling, simulation, training, odometry) as jobs: they report progress
// per stage and stop at the next check when cancelled. The CLI runs them directly, the GUI in a
// worker thread; the same job code serves both.
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace dynalabel::jobs {

struct Progress {
  std::string stage;      ///< e.g. "free space pass"
  std::size_t done = 0;   ///< units finished in this stage
  std::size_t total = 0;  ///< units in this stage (0: unknown)
  std::string message;    ///< optional detail ("loss 0.31")
};

/// Shared between the job and whoever may cancel it (copyable handle).
class CancelToken {
 public:
  CancelToken() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  void cancel() const { flag_->store(true); }
  bool cancelled() const { return flag_->load(); }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

class JobContext {
 public:
  using ProgressCallback = std::function<void(const Progress&)>;
  JobContext() = default;
  JobContext(ProgressCallback on_progress, CancelToken cancel)
      : on_progress_(std::move(on_progress)),
        cancel_(std::move(cancel)),
        progress_mutex_(std::make_shared<std::mutex>()) {}

  /// May be called from several worker threads; the callback never runs twice at once.
  void report(const std::string& stage, std::size_t done, std::size_t total,
              const std::string& message = {}) const;
  bool cancelled() const { return cancel_.cancelled(); }
  /// Throws dynalabel::Cancelled when cancellation was requested.
  void throwIfCancelled() const;
  const CancelToken& cancelToken() const { return cancel_; }

 private:
  ProgressCallback on_progress_;
  CancelToken cancel_;
  std::shared_ptr<std::mutex> progress_mutex_;  ///< shared by copies: one callback at a time
};

}  // namespace dynalabel::jobs
