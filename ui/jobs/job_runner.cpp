#include "ui/jobs/job_runner.hpp"

#include <QCoreApplication>
#include <QMetaObject>
#include <QThread>

#include "core/common/error.hpp"

namespace dynalabel::ui {

JobRunner::JobRunner(QObject* parent) : QObject(parent) {}

JobRunner::~JobRunner() {
  for (auto& [id, job] : jobs_) job->cancel.cancel();
  for (auto& [id, job] : jobs_)
    if (job->thread.joinable()) job->thread.join();
}

int JobRunner::start(const QString& name, Work work,
                     std::function<void(const QString&)> on_success) {
  const int id = next_id_++;
  auto job = std::make_unique<Running>();
  jobs::CancelToken cancel = job->cancel;
  Running* raw = job.get();
  jobs_.emplace(id, std::move(job));
  emit started(id, name);
  raw->thread = std::thread(
      [this, id, work = std::move(work), on_success = std::move(on_success), cancel]() mutable {
        jobs::JobContext context(
            [this, id](const jobs::Progress& p) {
              QMetaObject::invokeMethod(
                  this,
                  [this, id, p] {
                    emit progress(id, QString::fromStdString(p.stage), static_cast<qint64>(p.done),
                                  static_cast<qint64>(p.total), QString::fromStdString(p.message));
                  },
                  Qt::QueuedConnection);
            },
            cancel);
        bool ok = false, cancelled = false;
        QString message;
        try {
          message = work(context);
          ok = true;
        } catch (const Cancelled&) {
          cancelled = true;
          message = tr("cancelled");
        } catch (const std::exception& e) {
          message = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(
            this,
            [this, id, ok, cancelled, message, on_success] {
              auto it = jobs_.find(id);
              if (it != jobs_.end()) {
                if (it->second->thread.joinable()) it->second->thread.join();
                jobs_.erase(it);
              }
              if (ok && on_success) on_success(message);
              emit finished(id, ok, cancelled, message);
            },
            Qt::QueuedConnection);
      });
  return id;
}

void JobRunner::cancel(int id) {
  const auto it = jobs_.find(id);
  if (it != jobs_.end()) it->second->cancel.cancel();
}

void JobRunner::waitForAll() {
  while (!jobs_.empty()) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    QThread::msleep(5);
  }
  QCoreApplication::processEvents();
}

}  // namespace dynalabel::ui
