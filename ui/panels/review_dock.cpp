#include "ui/panels/review_dock.hpp"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <cmath>

#include "core/pipeline/labeller_doubt.hpp"
#include "ui/label_colors.hpp"
#include "ui/panels/set_names.hpp"
#include "ui/session/project_session.hpp"

namespace dynalabel::ui {
namespace {

/// A table cell that sorts by number.
class NumberItem : public QTableWidgetItem {
 public:
  explicit NumberItem(double v, int decimals)
      : QTableWidgetItem(QString::number(v, 'f', decimals)) {
    setData(Qt::UserRole, v);
  }
  bool operator<(const QTableWidgetItem& o) const override {
    return data(Qt::UserRole).toDouble() < o.data(Qt::UserRole).toDouble();
  }
};

QString statusName(store::ReviewStatus s) {
  switch (s) {
    case store::ReviewStatus::Todo:
      return ReviewDock::tr("to do");
    case store::ReviewStatus::InReview:
      return ReviewDock::tr("in review");
    case store::ReviewStatus::Accepted:
      return ReviewDock::tr("accepted");
    case store::ReviewStatus::Rejected:
      return ReviewDock::tr("rejected");
  }
  return {};
}

}  // namespace

ReviewDock::ReviewDock(ProjectSession& session, QWidget* parent)
    : QDockWidget(tr("IoU review"), parent), session_(session) {
  setObjectName("reviewDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* pick = new QHBoxLayout;
  pred_ = new QComboBox(body);
  pred_->setObjectName("predSet");
  truth_ = new QComboBox(body);
  truth_->setObjectName("truthSet");
  for (QComboBox* box : {pred_, truth_}) {
    box->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    box->setMinimumContentsLength(12);
  }
  pick->addWidget(pred_, 1);
  pick->addWidget(new QLabel(tr("against"), body));
  pick->addWidget(truth_, 1);
  auto* compute = new QPushButton(tr("Compute"), body);
  compute->setObjectName("computeIou");
  pick->addWidget(compute);
  layout->addLayout(pick);
  summary_ = new QLabel(body);
  layout->addWidget(summary_);
  table_ = new QTableWidget(0, 8, body);
  table_->setObjectName("iouTable");
  table_->setHorizontalHeaderLabels({tr("Scan"), tr("IoU"), tr("Precision"), tr("Recall"),
                                     tr("Review"), tr("Unsure %"), tr("Doubt"), tr("Why")});
  table_->horizontalHeaderItem(5)->setToolTip(
      tr("Model sets: share of points with a moving probability between 0.25 and 0.75"));
  table_->horizontalHeaderItem(6)->setToolTip(
      tr("The labeller's own doubt: objects near the candidate threshold, tracks that flip "
         "between moving and static, disagreement with a 3D-MiniNet set (sort to review the "
         "most doubtful first)"));
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();  // row numbers would be a second way of counting scans
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSortingEnabled(true);
  layout->addWidget(table_, 2);
  chart_ = new QChartView(body);
  chart_->setMinimumHeight(150);
  chart_->setRenderHint(QPainter::Antialiasing);
  layout->addWidget(chart_, 1);
  auto* actions = new QHBoxLayout;
  status_ = new QLabel(body);
  actions->addWidget(status_);
  comment_ = new QLineEdit(body);
  comment_->setPlaceholderText(tr("Comment on this scan"));
  actions->addWidget(comment_, 1);
  for (auto [text, status, name] :
       {std::tuple{tr("Accept"), 2, "accept"}, std::tuple{tr("Reject"), 3, "reject"},
        std::tuple{tr("In review"), 1, "inReview"}}) {
    auto* b = new QPushButton(text, body);
    b->setObjectName(name);
    connect(b, &QPushButton::clicked, this, [this, s = status] { review(s); });
    actions->addWidget(b);
  }
  layout->addLayout(actions);
  setWidget(body);

  connect(compute, &QPushButton::clicked, this, [this] {
    if (predSet() > 0 && truthSet() > 0) emit evaluateRequested(predSet(), truthSet());
  });
  connect(pred_, &QComboBox::currentIndexChanged, this, [this] { showMetrics(); });
  connect(truth_, &QComboBox::currentIndexChanged, this, [this] { showMetrics(); });
  connect(pred_, &QComboBox::activated, this, [this] { user_chose_ = true; });
  connect(truth_, &QComboBox::activated, this, [this] { user_chose_ = true; });
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    session_.setScan(
        static_cast<std::size_t>(table_->item(row, 0)->data(Qt::UserRole).toLongLong()));
  });
  connect(&session_, &ProjectSession::setsChanged, this, &ReviewDock::refreshSets);
  // An edit recounted the shown pair: the rows stay where the user sorted them.
  connect(&session_, &ProjectSession::metricsChanged, this, [this](std::int64_t set) {
    if (set == predSet()) showMetrics(true);
  });
  connect(&session_, &ProjectSession::projectChanged, this, [this] {
    unsure_by_set_.clear();  // set ids belong to a project: choose the pair afresh
    doubt_by_source_.clear();
    user_chose_ = false;
    refreshSets();
  });
  connect(&session_, &ProjectSession::scanChanged, this, [this](std::size_t scan) {
    if (!session_.hasProject()) return;
    const auto r = session_.project().review(session_.sequenceId(), scan);
    status_->setText(tr("Scan %1: %2").arg(scan).arg(statusName(r.status)));
    comment_->setText(QString::fromStdString(r.comment));
  });
}

std::int64_t ReviewDock::predSet() const {
  return pred_->currentData().toLongLong();
}
std::int64_t ReviewDock::truthSet() const {
  return truth_->currentData().toLongLong();
}
int ReviewDock::rows() const {
  return table_->rowCount();
}

void ReviewDock::refreshSets() {
  const auto keep_pred = predSet(), keep_truth = truthSet();
  pred_->blockSignals(true);
  truth_->blockSignals(true);
  pred_->clear();
  truth_->clear();
  if (session_.hasProject() && session_.hasSequence()) {
    const auto sets = session_.project().labelSets(session_.sequenceId());
    for (const auto& s : sets) {
      for (QComboBox* box : {pred_, truth_}) {
        box->addItem(setDisplayName(s), static_cast<qlonglong>(s.id));
        box->setItemData(box->count() - 1, labelSetToolTip(s), Qt::ToolTipRole);
      }
    }
    // Keep what the user chose; by default the newest non-truth set against the ground truth.
    std::int64_t pred = user_chose_ ? keep_pred : 0, truth = user_chose_ ? keep_truth : 0;
    for (const auto& s : sets) {
      if (!user_chose_ && s.kind != store::LabelSetKind::GroundTruth) pred = s.id;
      if (!user_chose_ && s.kind == store::LabelSetKind::GroundTruth && truth == 0) truth = s.id;
    }
    // Nothing to review yet (only the ground truth): no pair, not the truth against itself.
    pred_->setCurrentIndex(pred_->findData(static_cast<qlonglong>(pred)));
    truth_->setCurrentIndex(truth_->findData(static_cast<qlonglong>(truth)));
  }
  pred_->blockSignals(false);
  truth_->blockSignals(false);
  showMetrics(true);
}

void ReviewDock::showMetrics(bool keep_order) {
  const int sort_column = table_->horizontalHeader()->sortIndicatorSection();
  const Qt::SortOrder sort_order = table_->horizontalHeader()->sortIndicatorOrder();
  const bool had_rows = table_->rowCount() > 0;
  table_->setSortingEnabled(false);
  table_->setRowCount(0);
  summary_->clear();
  std::vector<double> scores(session_.scanCount(), std::nan(""));
  replaceChart(new QChart);  // no axes without data
  if (!session_.hasProject() || predSet() <= 0) {
    if (session_.hasSequence())
      summary_->setText(tr("Nothing to review yet: run the labeller, then compute the IoU."));
    emit scoresChanged(scores);
    return;
  }
  // A model set's probabilities tell where it is unsure, also without a ground truth.
  if (session_.project().labelSet(predSet()).kind == store::LabelSetKind::Model &&
      !unsure_by_set_.count(predSet())) {
    auto& shares = unsure_by_set_[predSet()];
    for (std::size_t i = 0; i < session_.scanCount(); ++i) {
      const auto p = session_.project().loadFlags(predSet(), i);
      shares.push_back(p ? 100.0 * uncertainShare(*p) : std::nan(""));
    }
  }
  const auto cached = unsure_by_set_.find(predSet());
  const std::vector<double> unsure =
      cached == unsure_by_set_.end() ? std::vector<double>{} : cached->second;
  const std::map<std::size_t, pipeline::ScanDoubt> doubt = doubtOf(predSet());
  if (truthSet() <= 0 && unsure.empty() && doubt.empty()) {
    emit scoresChanged(scores);
    return;
  }
  const auto metrics = truthSet() > 0 ? session_.project().metrics(predSet(), truthSet())
                                      : std::vector<store::MetricRecord>{};
  auto add_unsure = [&](int row, std::size_t scan) {
    if (scan < unsure.size() && !std::isnan(unsure[scan]))
      table_->setItem(row, 5, new NumberItem(unsure[scan], 1));
    const auto d = doubt.find(scan);
    if (d == doubt.end()) return;
    table_->setItem(row, 6, new NumberItem(d->second.score(), 1));
    table_->setItem(row, 7, new QTableWidgetItem(doubtReason(d->second)));
  };
  std::map<std::size_t, store::ReviewStatus> reviews;
  for (const auto& r : session_.project().reviews(session_.sequenceId()))
    reviews[r.scan] = r.status;
  auto add_review = [&](int row, std::size_t scan) {
    const auto r = reviews.find(scan);
    table_->setItem(row, 4,
                    new QTableWidgetItem(
                        statusName(r == reviews.end() ? store::ReviewStatus::Todo : r->second)));
  };
  auto* series = new QLineSeries;
  double sum = 0.0;
  int n = 0;
  for (const auto& m : metrics) {
    if (!m.scan) {
      summary_->setText(tr("pooled IoU %1, precision %2, recall %3")
                            .arg(m.iou, 0, 'f', 3)
                            .arg(m.precision, 0, 'f', 3)
                            .arg(m.recall, 0, 'f', 3));
      continue;
    }
    const int row = table_->rowCount();
    table_->insertRow(row);
    auto* scan = new NumberItem(static_cast<double>(*m.scan), 0);
    scan->setData(Qt::UserRole, static_cast<qlonglong>(*m.scan));
    table_->setItem(row, 0, scan);
    table_->setItem(row, 1, new NumberItem(m.iou, 3));
    table_->setItem(row, 2, new NumberItem(m.precision, 3));
    table_->setItem(row, 3, new NumberItem(m.recall, 3));
    add_review(row, *m.scan);
    add_unsure(row, *m.scan);
    series->append(static_cast<qreal>(*m.scan), m.iou);
    if (*m.scan < scores.size()) scores[*m.scan] = m.iou;
    sum += m.iou;
    ++n;
  }
  if (n > 0)
    summary_->setText(
        tr("mean IoU %1 over %2 scans · %3").arg(sum / n, 0, 'f', 3).arg(n).arg(summary_->text()));
  if (n == 0)
    for (std::size_t i = 0; i < session_.scanCount(); ++i) {
      if (i >= unsure.size() && !doubt.count(i)) continue;
      const int row = table_->rowCount();
      table_->insertRow(row);
      auto* scan = new NumberItem(static_cast<double>(i), 0);
      scan->setData(Qt::UserRole, static_cast<qlonglong>(i));
      table_->setItem(row, 0, scan);
      add_review(row, i);
      add_unsure(row, i);
    }
  table_->setSortingEnabled(true);
  if (keep_order && had_rows)
    table_->sortItems(sort_column, sort_order);
  else if (n > 0)
    table_->sortItems(1, Qt::AscendingOrder);  // worst first
  else
    table_->sortItems(unsure.empty() ? 6 : 5, Qt::DescendingOrder);  // most unsure first
  auto* chart = new QChart;
  series->setName(tr("IoU per scan"));
  chart->addSeries(series);
  auto* x = new QValueAxis;
  x->setTitleText(tr("scan"));
  x->setLabelFormat("%d");
  auto* y = new QValueAxis;
  y->setRange(0.0, 1.0);
  y->setTitleText(tr("IoU"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  chart->legend()->hide();
  replaceChart(chart);
  emit scoresChanged(scores);
}

std::map<std::size_t, pipeline::ScanDoubt> ReviewDock::doubtOf(std::int64_t set) {
  auto& project = session_.project();
  // The labeller's doubt belongs to the automatic set the shown labels descend from; a model
  // set of the sequence, the newest, is what it is compared with.
  std::optional<std::int64_t> source;
  for (std::optional<std::int64_t> s = set; s; s = project.labelSet(*s).parent_id)
    if (project.labelSet(*s).kind == store::LabelSetKind::Auto) {
      source = s;
      break;
    }
  if (!source) return {};
  std::optional<std::int64_t> model;
  for (const auto& s : project.labelSets(session_.sequenceId()))
    if (s.kind == store::LabelSetKind::Model) model = s.id;
  const auto key = std::make_pair(*source, model.value_or(0));
  auto found = doubt_by_source_.find(key);
  if (found == doubt_by_source_.end()) {
    std::map<std::size_t, pipeline::ScanDoubt> by_scan;
    for (const auto& d : pipeline::labellerDoubt(project, *source, model)) by_scan[d.scan] = d;
    found = doubt_by_source_.emplace(key, std::move(by_scan)).first;
  }
  return found->second;
}

QString ReviewDock::doubtReason(const pipeline::ScanDoubt& d) {
  QStringList why;
  if (d.near_threshold > 0)
    why << tr("%n object(s) near the candidate threshold", "", static_cast<int>(d.near_threshold));
  if (d.flipping > 0) why << tr("%n track(s) flip", "", static_cast<int>(d.flipping));
  if (d.model_disagreement && *d.model_disagreement >= 0.005)
    why << tr("the model disagrees on %1 % of points")
               .arg(100.0 * *d.model_disagreement, 0, 'f', 1);
  return why.join(tr("; "));
}

void ReviewDock::replaceChart(QChart* chart) {
  // A chart view releases, not deletes, the chart it showed.
  QChart* old = chart_->chart();
  chart_->setChart(chart);
  delete old;
}

void ReviewDock::review(int status) {
  if (!session_.hasProject() || !session_.hasSequence()) return;
  const auto s = static_cast<store::ReviewStatus>(status);
  session_.project().setReview(session_.sequenceId(), session_.currentScan(), s,
                               session_.property("author").toString().toStdString(),
                               comment_->text().toStdString());
  status_->setText(tr("Scan %1: %2").arg(session_.currentScan()).arg(statusName(s)));
  emit reviewChanged();
  showMetrics(true);
}

}  // namespace dynalabel::ui
