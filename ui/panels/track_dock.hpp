#pragma once
// The objects the labeller tracked, in the shown scan: each track's points here, whether it
// moves here and how its state runs over time. Clicking one selects it; "along the track" gives
// the target class to that object in every scan it was followed in (forwards and backwards until
// it leaves), previewed first and applied as one undo step.
#include <map>
#include <optional>
#include <vector>

#include <QDockWidget>

#include "core/store/project.hpp"
#include "core/tracking/tracker.hpp"

class QLabel;
class QPushButton;
class QTableWidget;

namespace dynalabel::ui {

class ProjectSession;

class TrackDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit TrackDock(ProjectSession& session, QWidget* parent = nullptr);
  void refresh();
  int rows() const;
  QString cell(int row, int column) const;
  /// Selects the points of a row's track in the shown scan.
  void selectRow(int row);
  /// What an edit along the track of the selected (or last edited) points would change; shown
  /// in the dock until applied. False when those points are on no track.
  bool preview();
  /// Applies the previewed edit as one undo step.
  void apply();
  const std::vector<store::ScanEdit>& pending() const { return pending_; }

 private:
  const std::vector<tracking::Track>& tracksOf(std::int64_t set);
  void clearPreview();

  ProjectSession& session_;
  QTableWidget* table_ = nullptr;
  QLabel* summary_ = nullptr;
  QPushButton* preview_button_ = nullptr;
  QPushButton* apply_button_ = nullptr;
  std::map<std::int64_t, std::vector<tracking::Track>> tracks_;  ///< by set; never change
  std::vector<store::ScanEdit> pending_;
  std::optional<std::uint32_t> pending_track_;
  std::optional<std::int64_t> source_;
};

}  // namespace dynalabel::ui
