#include "ui/panels/overview_dock.hpp"

#include <QHeaderView>
#include <QTableWidget>

#include "core/pipeline/project_overview.hpp"
#include "ui/recall_by_distance.hpp"
#include "ui/session/project_session.hpp"

namespace dynalabel::ui {
namespace {

enum Column {
  kSequence,
  kSet,
  kMean,
  kPooled,
  kPrecision,
  kRecall,
  kRecallByRange,
  kAccepted,
  kRejected,
  kToDo,
  kLook
};

QString number(const std::optional<double>& v) {
  return v ? QString::number(*v, 'f', 3) : QStringLiteral("–");
}

}  // namespace

OverviewDock::OverviewDock(ProjectSession& session, QWidget* parent)
    : QDockWidget(tr("Project overview"), parent), session_(session) {
  setObjectName("overviewDock");
  table_ = new QTableWidget(0, kLook + 1, this);
  table_->setObjectName("overviewTable");
  table_->setHorizontalHeaderLabels({tr("Sequence"), tr("Label set"), tr("Mean IoU"),
                                     tr("Pooled IoU"), tr("Precision"), tr("Recall"),
                                     tr("Recall by distance"), tr("Accepted"), tr("Rejected"),
                                     tr("To do"), tr("To look at")});
  table_->horizontalHeaderItem(kRecallByRange)
      ->setToolTip(tr("Recall of the points in each band of distance from the sensor: whether "
                      "what the labels miss lies near the sensor or far from it"));
  table_->horizontalHeaderItem(kLook)->setToolTip(
      tr("Scans not accepted yet, the worst IoU first"));
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  setWidget(table_);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) { openRow(row); });
  connect(&session_, &ProjectSession::projectChanged, this, &OverviewDock::refresh);
  connect(&session_, &ProjectSession::setsChanged, this, &OverviewDock::refresh);
  connect(&session_, &ProjectSession::metricsChanged, this, &OverviewDock::refresh);
}

void OverviewDock::refresh() {
  table_->setRowCount(0);
  if (!session_.hasProject()) return;
  for (const auto& r : pipeline::projectOverview(session_.project())) {
    const int row = table_->rowCount();
    table_->insertRow(row);
    auto* sequence = new QTableWidgetItem(QString::fromStdString(r.sequence));
    sequence->setData(Qt::UserRole, static_cast<qlonglong>(r.sequence_id));
    sequence->setToolTip(tr("%1 scans").arg(r.scans));
    auto* set = new QTableWidgetItem(
        QStringLiteral("%1: %2").arg(r.set_id).arg(QString::fromStdString(r.set_name)));
    set->setData(Qt::UserRole, static_cast<qlonglong>(r.set_id));
    QStringList look;
    for (std::size_t k = 0; k < r.to_look_at.size() && k < 8; ++k)
      look << QString::number(r.to_look_at[k]);
    if (r.to_look_at.size() > 8) look << QStringLiteral("…");
    auto* to_look = new QTableWidgetItem(look.join(", "));
    to_look->setData(Qt::UserRole,
                     r.to_look_at.empty() ? -1 : static_cast<qlonglong>(r.to_look_at.front()));
    const QString by_range = recallByDistance(r.pooled_by_range);
    const QString cells[] = {number(r.mean_iou),
                             number(r.pooled_iou),
                             number(r.pooled_precision),
                             number(r.pooled_recall),
                             by_range.isEmpty() ? QStringLiteral("–") : by_range,
                             QString::number(r.accepted),
                             QString::number(r.rejected),
                             QString::number(r.to_do)};
    table_->setItem(row, kSequence, sequence);
    table_->setItem(row, kSet, set);
    for (int c = kMean; c <= kToDo; ++c)
      table_->setItem(row, c, new QTableWidgetItem(cells[c - kMean]));
    table_->setItem(row, kLook, to_look);
  }
}

int OverviewDock::rows() const {
  return table_->rowCount();
}

QString OverviewDock::cell(int row, int column) const {
  const auto* item = table_->item(row, column);
  return item ? item->text() : QString();
}

void OverviewDock::openRow(int row) {
  if (row < 0 || row >= table_->rowCount()) return;
  const auto sequence = table_->item(row, kSequence)->data(Qt::UserRole).toLongLong();
  const auto set = table_->item(row, kSet)->data(Qt::UserRole).toLongLong();
  const auto first = table_->item(row, kLook)->data(Qt::UserRole).toLongLong();
  if (sequence != session_.sequenceId()) session_.selectSequence(sequence);
  session_.setShownSet(set);
  if (first >= 0) session_.setScan(static_cast<std::size_t>(first));
}

}  // namespace dynalabel::ui
