#include "ui/panels/trajectory_dock.hpp"

#include <algorithm>
#include <map>

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <cmath>
#include <memory>

#include "core/evaluation/trajectory_metrics.hpp"
#include "core/store/project.hpp"
#include "ui/session/project_session.hpp"

namespace dynalabel::ui {
namespace {

struct Evaluated {
  QString name;
  Trajectory trajectory;
  std::optional<evaluation::TrajectoryErrors> errors;
};

QLineSeries* pathSeries(const QString& name, const Trajectory& t, double& lo_x, double& hi_x,
                        double& lo_y, double& hi_y) {
  auto* series = new QLineSeries;
  series->setName(name);
  for (const auto& p : t.poses()) {
    const double x = p.pose.translation().x(), y = p.pose.translation().y();
    series->append(x, y);
    lo_x = std::min(lo_x, x);
    hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y);
    hi_y = std::max(hi_y, y);
  }
  return series;
}

QString lengthText(double metres) {
  return QCoreApplication::translate("TrajectoryDock", "%1 m").arg(metres);
}

}  // namespace

TrajectoryDock::TrajectoryDock(ProjectSession& session, QWidget* parent)
    : QDockWidget(tr("Trajectories"), parent), session_(session) {
  setObjectName("trajectoryDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* tabs = new QTabWidget(body);
  path_view_ = new QChartView(tabs);
  path_view_->setRenderHint(QPainter::Antialiasing);
  bars_view_ = new QChartView(tabs);
  tabs->addTab(path_view_, tr("Top view"));
  tabs->addTab(bars_view_, tr("Relative error"));
  layout->addWidget(tabs, 2);
  table_ = new QTableWidget(0, 7, body);
  table_->setHorizontalHeaderLabels({tr("Trajectory"), tr("Poses"), tr("Rel. translation %"),
                                     tr("Rel. rotation °/m"), tr("ATE RMSE m"),
                                     tr("Jump at mapping m"), tr("Other steps m")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSortingEnabled(true);
  layout->addWidget(table_, 1);
  summary_ = new QLabel(body);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  auto* run_row = new QHBoxLayout;
  run_row->addWidget(new QLabel(tr("Deskew passes:"), body));
  passes_ = new QSpinBox(body);
  passes_->setRange(1, 5);
  passes_->setToolTip(
      tr("1: online LOAM, each sweep undistorted at the velocity of the one before. More: the "
         "recorded sequence is run again, undistorting each sweep by the motion the pass before "
         "estimated over it (more accurate, each pass as slow as the first)."));
  run_row->addWidget(passes_);
  auto* compare = new QPushButton(tr("Run LOAM and dynamic-aware LOAM"), body);
  connect(compare, &QPushButton::clicked, this, &TrajectoryDock::compareRequested);
  run_row->addWidget(compare, 1);
  layout->addLayout(run_row);
  setWidget(body);
  connect(&session_, &ProjectSession::sequenceChanged, this, &TrajectoryDock::refresh);
  connect(&session_, &ProjectSession::projectChanged, this, &TrajectoryDock::refresh);
  refresh();
}

void TrajectoryDock::refresh() {
  table_->setSortingEnabled(false);
  table_->setRowCount(0);
  auto* path_chart = new QChart;
  auto* bars_chart = new QChart;
  path_chart->setTitle(tr("Sensor path, top view (x, y in metres)"));
  bars_chart->setTitle(tr("Relative translational error per segment length"));
  summary_->clear();
  if (session_.hasProject() && session_.hasSequence()) {
    const Trajectory truth = posesAtScans(*session_.sequence());
    std::vector<Evaluated> items;
    // The newest stored trajectory of each name (re-runs replace older ones in the view).
    std::map<std::string, store::TrajectoryRecord> newest;
    for (const auto& r : session_.project().trajectories(session_.sequenceId()))
      if (!newest.count(r.name) || newest[r.name].id < r.id) newest[r.name] = r;
    for (const auto& [name, record] : newest) {
      Evaluated e{QString::fromStdString(name), session_.project().loadTrajectory(record.id), {}};
      if (!truth.empty()) {
        try {
          e.errors = evaluation::evaluateTrajectory(e.trajectory, truth);
        } catch (const std::exception&) {
          // Too few poses in common with the ground truth: shown, not scored.
        }
      }
      items.push_back(std::move(e));
    }
    double lo_x = 1e30, hi_x = -1e30, lo_y = 1e30, hi_y = -1e30;
    if (!truth.empty())
      path_chart->addSeries(pathSeries(tr("Ground truth"), truth, lo_x, hi_x, lo_y, hi_y));
    for (const auto& e : items)
      path_chart->addSeries(pathSeries(e.name, e.trajectory, lo_x, hi_x, lo_y, hi_y));
    if (lo_x <= hi_x) {
      // The same scale on both axes, so the paths keep their shape.
      const double span = std::max({hi_x - lo_x, hi_y - lo_y, 1.0}) * 0.55;
      const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
      auto* ax = new QValueAxis;
      auto* ay = new QValueAxis;
      ax->setRange(cx - span, cx + span);
      ay->setRange(cy - span, cy + span);
      path_chart->addAxis(ax, Qt::AlignBottom);
      path_chart->addAxis(ay, Qt::AlignLeft);
      for (auto* s : path_chart->series()) {
        s->attachAxis(ax);
        s->attachAxis(ay);
      }
      // Equal ranges are not enough: the plot area is rarely square. Widen the longer side's
      // range so a metre is as long in x as in y, whenever the plot area changes size.
      auto adjusting = std::make_shared<bool>(false);
      connect(path_chart, &QChart::plotAreaChanged, ax,
              [ax, ay, cx, cy, span, adjusting](const QRectF& area) {
                if (*adjusting || area.width() <= 1.0 || area.height() <= 1.0) return;
                const double aspect = area.width() / area.height();
                const double sx = aspect > 1.0 ? span * aspect : span;
                const double sy = aspect > 1.0 ? span : span / aspect;
                // New ranges relabel the axes, which moves the plot area again: not from
                // inside this handler, and only for changes of more than half a percent.
                *adjusting = true;
                if (std::abs((ax->max() - ax->min()) - 2.0 * sx) > 5e-3 * sx)
                  ax->setRange(cx - sx, cx + sx);
                if (std::abs((ay->max() - ay->min()) - 2.0 * sy) > 5e-3 * sy)
                  ay->setRange(cy - sy, cy + sy);
                *adjusting = false;
              });
    }

    auto* bars = new QBarSeries;
    QStringList categories;
    std::vector<double> lengths;
    for (const auto& e : items)
      if (e.errors)
        for (const auto& s : e.errors->segments)
          if (s.segments && std::find(lengths.begin(), lengths.end(), s.length_m) == lengths.end())
            lengths.push_back(s.length_m);
    std::sort(lengths.begin(), lengths.end());
    for (const double l : lengths) categories << lengthText(l);
    double highest = 0.0;
    for (const auto& e : items) {
      const int row = table_->rowCount();
      table_->insertRow(row);
      auto set_cell = [&](int column, const QString& text, double value) {
        auto* item = new QTableWidgetItem(text);
        item->setData(Qt::UserRole, value);
        table_->setItem(row, column, item);
      };
      set_cell(0, e.name, 0.0);
      set_cell(1, QString::number(e.trajectory.size()), static_cast<double>(e.trajectory.size()));
      if (!e.errors) continue;
      const auto& m = *e.errors;
      set_cell(2, QString::number(m.mean_translation_percent, 'f', 2), m.mean_translation_percent);
      set_cell(3, QString::number(m.mean_rotation_deg_per_m, 'f', 3), m.mean_rotation_deg_per_m);
      set_cell(4, QString::number(m.ate_rmse_m, 'f', 3), m.ate_rmse_m);
      set_cell(5, QString::number(m.mapping_step_error_mean_m, 'f', 3),
               m.mapping_step_error_mean_m);
      set_cell(6, QString::number(m.other_step_error_mean_m, 'f', 3), m.other_step_error_mean_m);
      auto* set = new QBarSet(e.name);
      for (const double l : lengths) {
        double value = 0.0;
        for (const auto& s : m.segments)
          if (s.length_m == l) value = s.translation_percent;
        *set << value;
        highest = std::max(highest, value);
      }
      bars->append(set);
    }
    bars_chart->addSeries(bars);
    auto* categories_axis = new QBarCategoryAxis;
    categories_axis->append(categories);
    auto* percent = new QValueAxis;
    percent->setRange(0.0, std::max(1.0, highest * 1.15));
    percent->setTitleText(tr("translation error %"));
    bars_chart->addAxis(categories_axis, Qt::AlignBottom);
    bars_chart->addAxis(percent, Qt::AlignLeft);
    bars->attachAxis(categories_axis);
    bars->attachAxis(percent);

    // The paper's headline: how much less drift the dynamic-aware estimate has.
    const Evaluated* standard = nullptr;
    const Evaluated* aware = nullptr;
    for (const auto& e : items) {
      if (!e.errors) continue;
      if (e.name == "loam") standard = &e;
      if (e.name.startsWith("loam-dynamic-aware")) aware = &e;
    }
    if (standard && aware && standard->errors->mean_translation_percent > 0.0)
      summary_->setText(tr("Dynamic-aware LOAM: %1 % less relative translational error than LOAM.")
                            .arg(100.0 * (1.0 - aware->errors->mean_translation_percent /
                                                    standard->errors->mean_translation_percent),
                                 0, 'f', 1));
    else if (items.empty())
      summary_->setText(tr("No trajectories yet: run the comparison."));
  }
  // A chart view releases, not deletes, the chart it showed.
  QChart* old_path = path_view_->chart();
  QChart* old_bars = bars_view_->chart();
  path_view_->setChart(path_chart);
  bars_view_->setChart(bars_chart);
  delete old_path;
  delete old_bars;
  table_->setSortingEnabled(true);
}

std::pair<double, double> TrajectoryDock::pathMetresPerPixel() const {
  QChart* chart = path_view_->chart();
  if (!chart) return {0.0, 0.0};
  const auto x = chart->axes(Qt::Horizontal), y = chart->axes(Qt::Vertical);
  const QRectF area = chart->plotArea();
  if (x.isEmpty() || y.isEmpty() || area.width() <= 0.0 || area.height() <= 0.0) return {0.0, 0.0};
  const auto* ax = qobject_cast<QValueAxis*>(x.first());
  const auto* ay = qobject_cast<QValueAxis*>(y.first());
  if (!ax || !ay) return {0.0, 0.0};
  return {(ax->max() - ax->min()) / area.width(), (ay->max() - ay->min()) / area.height()};
}

int TrajectoryDock::rows() const {
  return table_->rowCount();
}

int TrajectoryDock::plottedTrajectories() const {
  return path_view_->chart() ? static_cast<int>(path_view_->chart()->series().size()) : 0;
}

QString TrajectoryDock::cell(int row, int column) const {
  const auto* item = table_->item(row, column);
  return item ? item->text() : QString();
}

int TrajectoryDock::deskewPasses() const {
  return passes_->value();
}

void TrajectoryDock::setDeskewPasses(int passes) {
  passes_->setValue(passes);
}

}  // namespace dynalabel::ui
