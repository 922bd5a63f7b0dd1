#pragma once
// Runs core jobs on worker threads for the GUI: progress and completion come back to the UI
// thread as signals; each job can be cancelled. The UI never blocks on a job.
#include <functional>
#include <map>
#include <memory>
#include <thread>

#include <QObject>
#include <QString>

#include "core/jobs/job.hpp"

namespace dynalabel::ui {

class JobRunner : public QObject {
  Q_OBJECT
 public:
  using Work = std::function<QString(const jobs::JobContext&)>;  ///< returns a result message
  explicit JobRunner(QObject* parent = nullptr);
  ~JobRunner() override;

  /// Starts `work` on its own thread; `on_success` runs on the UI thread afterwards.
  int start(const QString& name, Work work, std::function<void(const QString&)> on_success = {});
  void cancel(int id);
  int running() const { return static_cast<int>(jobs_.size()); }
  /// Processes events until every job has finished (tests, shutdown).
  void waitForAll();

 signals:
  void started(int id, const QString& name);
  void progress(int id, const QString& stage, qint64 done, qint64 total, const QString& message);
  void finished(int id, bool ok, bool cancelled, const QString& message);

 private:
  struct Running {
    std::thread thread;
    jobs::CancelToken cancel;
  };
  std::map<int, std::unique_ptr<Running>> jobs_;
  int next_id_ = 1;
};

}  // namespace dynalabel::ui
