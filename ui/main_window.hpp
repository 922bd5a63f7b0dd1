#pragma once
// The main window: range image above the 3D view, the timeline below, docks for label sets,
// IoU review, background jobs, edit history and filters; menus and toolbars for every action.
#include <optional>
#include <vector>

#include <QMainWindow>

#include "core/learning/trainer.hpp"

#include "ui/label_colors.hpp"
#include "ui/views/range_image_view.hpp"

class QActionGroup;
class QComboBox;
class QSpinBox;
class QLabel;
class QMenu;

namespace dynalabel::ui {

class ProjectSession;
class PointCloudView;
class TimelineWidget;
class SetsDock;
class ReviewDock;
class JobsDock;
class HistoryDock;
class JobRunner;
class TrajectoryDock;
class ColorLegend;
class OverviewDock;
class TrackDock;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  ProjectSession& session() { return *session_; }
  JobRunner& jobs() { return *runner_; }
  RangeImageView* rangeView() const { return range_view_; }
  PointCloudView* cloudView() const { return cloud_view_; }
  ReviewDock* reviewDock() const { return review_dock_; }
  TimelineWidget* timeline() const { return timeline_; }
  TrajectoryDock* trajectoryDock() const { return trajectory_dock_; }
  ColorLegend* legend() const { return legend_; }
  OverviewDock* overviewDock() const { return overview_dock_; }
  TrackDock* trackDock() const { return track_dock_; }

  /// Opens a project; shows a message and returns false when that fails.
  bool openProject(const QString& path, bool create = false);
  /// Simulates and imports the demo sequence, opens it and starts the labeler (asynchronous).
  void startDemo(const QString& folder = {});
  int runLabeler();
  int computeIou(std::int64_t pred, std::int64_t truth);
  /// Trains 3D-MiniNet in the background; the model is registered in the project.
  int trainModel(const std::vector<std::int64_t>& train_sets,
                 const std::vector<std::int64_t>& val_sets, const learning::TrainConfig& config,
                 const QString& model_path);
  /// Runs a model on the current sequence; the new 'model' set is shown against the one before.
  int runInference(const QString& model_path);
  /// Runs the starter model that ships with dynalabel: the one that compares scans where the
  /// sequence has poses, else the one that sees each scan alone (as `infer` without --model).
  int runStarterModel();
  /// Standard LOAM, and dynamic-aware LOAM with `labels` when given; shows the comparison and
  /// the map with the dynamic points left out.
  int runOdometryComparison(std::optional<std::int64_t> labels);
  void setTool(Tool tool);
  void setColorMode(ColorMode mode);
  QList<QAction*> allActions() const;

 protected:
  void closeEvent(QCloseEvent*) override;
  void showEvent(QShowEvent*) override;
  void dragEnterEvent(QDragEnterEvent*) override;
  void dropEvent(QDropEvent*) override;

 private:
  void buildActions();
  void buildToolBars();
  void buildDocks();
  void buildMenus();
  void newProject();
  void openProjectDialog();
  void addSequenceDialog();
  void addSequencePath(const QString& path);
  void exportDialog();
  void trainDialog();
  void inferenceDialog();
  void showError(const QString& message);
  void updateTitle();
  void refreshRecentMenu();
  void fitDockTabs();

  /// Raised whenever docks or tool bars change: an older saved layout is then not restored.
  static constexpr int kLayoutVersion = 2;

  ProjectSession* session_ = nullptr;
  JobRunner* runner_ = nullptr;
  RangeImageView* range_view_ = nullptr;
  PointCloudView* cloud_view_ = nullptr;
  TimelineWidget* timeline_ = nullptr;
  SetsDock* sets_dock_ = nullptr;
  ReviewDock* review_dock_ = nullptr;
  JobsDock* jobs_dock_ = nullptr;
  HistoryDock* history_dock_ = nullptr;
  TrajectoryDock* trajectory_dock_ = nullptr;
  ColorLegend* legend_ = nullptr;
  OverviewDock* overview_dock_ = nullptr;
  TrackDock* track_dock_ = nullptr;
  QAction* show_map_ = nullptr;
  QAction* flip_average_ = nullptr;     ///< models run averaged with each scan's mirror image
  QAction* temporal_fusion_ = nullptr;  ///< model labels fused over the scans along the poses
  QString last_model_;
  QLabel* hover_ = nullptr;
  QComboBox* color_mode_ = nullptr;
  QComboBox* target_class_ = nullptr;
  QSpinBox* instance_ = nullptr;
  QSpinBox* brush_radius_ = nullptr;
  QSpinBox* aggregation_ = nullptr;
  QComboBox* camera_ = nullptr;
  QActionGroup* tools_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QMenu* hide_menu_ = nullptr;
  QList<QAction*> actions_;
  bool demo_running_ = false;
  bool tabs_checked_ = false;
};

}  // namespace dynalabel::ui
