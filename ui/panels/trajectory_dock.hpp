#pragma once
// Trajectory comparison (the paper's odometry result): the ground truth and the stored LOAM and
// dynamic-aware LOAM estimates of the sequence side by side in a top-down plot, their relative
// translational error per segment length as grouped bars, and a table of every metric.
#include <utility>

#include <QDockWidget>

class QChartView;
class QSpinBox;
class QTableWidget;
class QLabel;

namespace dynalabel::ui {

class ProjectSession;

class TrajectoryDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit TrajectoryDock(ProjectSession& session, QWidget* parent = nullptr);
  /// Re-reads the sequence's stored trajectories and evaluates them.
  void refresh();
  int rows() const;
  /// Lines in the top-down plot (ground truth included).
  int plottedTrajectories() const;
  QString cell(int row, int column) const;
  /// Metres per pixel along x and along y of the top view (equal: the paths keep their shape).
  std::pair<double, double> pathMetresPerPixel() const;
  /// How often the next comparison runs over the sequence (1: online LOAM).
  int deskewPasses() const;
  void setDeskewPasses(int passes);

 signals:
  void compareRequested();

 private:
  ProjectSession& session_;
  QChartView* path_view_ = nullptr;
  QChartView* bars_view_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* summary_ = nullptr;
  QSpinBox* passes_ = nullptr;
};

}  // namespace dynalabel::ui
