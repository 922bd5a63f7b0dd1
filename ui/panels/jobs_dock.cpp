#include "ui/panels/jobs_dock.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include "ui/jobs/job_runner.hpp"

namespace dynalabel::ui {

JobsDock::JobsDock(JobRunner& runner, QWidget* parent)
    : QDockWidget(tr("Background jobs"), parent), runner_(runner) {
  setObjectName("jobsDock");
  auto* scroll = new QScrollArea(this);
  auto* body = new QWidget(scroll);
  list_ = new QVBoxLayout(body);
  list_->addStretch(1);
  scroll->setWidget(body);
  scroll->setWidgetResizable(true);
  setWidget(scroll);

  connect(&runner_, &JobRunner::started, this, [this](int id, const QString& name) {
    Row row;
    row.widget = new QWidget;
    auto* layout = new QVBoxLayout(row.widget);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* head = new QHBoxLayout;
    head->addWidget(new QLabel(QString("<b>%1</b>").arg(name.toHtmlEscaped())), 1);
    row.cancel = new QPushButton(tr("Cancel"));
    row.cancel->setObjectName(QString("cancelJob%1").arg(id));
    connect(row.cancel, &QPushButton::clicked, this, [this, id] { runner_.cancel(id); });
    head->addWidget(row.cancel);
    layout->addLayout(head);
    row.bar = new QProgressBar;
    row.bar->setRange(0, 0);
    layout->addWidget(row.bar);
    row.text = new QLabel(tr("starting"));
    row.text->setWordWrap(true);
    layout->addWidget(row.text);
    row.clock.start();
    list_->insertWidget(0, row.widget);
    rows_[id] = row;
  });
  connect(&runner_, &JobRunner::progress, this,
          [this](int id, const QString& stage, qint64 done, qint64 total, const QString& message) {
            auto it = rows_.find(id);
            if (it == rows_.end()) return;
            Row& row = it->second;
            if (stage != row.stage) {
              row.stage = stage;
              row.clock.restart();
            }
            row.bar->setRange(0, static_cast<int>(std::max<qint64>(total, 1)));
            row.bar->setValue(static_cast<int>(done));
            QString eta;
            if (done > 0 && total > done) {
              const double left = static_cast<double>(row.clock.elapsed()) / 1000.0 *
                                  static_cast<double>(total - done) / static_cast<double>(done);
              eta = tr(" · about %1 s left").arg(static_cast<int>(std::ceil(left)));
            }
            row.text->setText(
                tr("%1: %2 of %3%4 %5").arg(stage).arg(done).arg(total).arg(eta).arg(message));
          });
  connect(&runner_, &JobRunner::finished, this,
          [this](int id, bool ok, bool cancelled, const QString& message) {
            auto it = rows_.find(id);
            if (it == rows_.end()) return;
            Row& row = it->second;
            row.bar->setRange(0, 1);
            row.bar->setValue(ok ? 1 : 0);
            row.cancel->setEnabled(false);
            row.text->setText(ok          ? tr("done: %1").arg(message)
                              : cancelled ? tr("cancelled")
                                          : tr("failed: %1").arg(message));
          });
}

}  // namespace dynalabel::ui
