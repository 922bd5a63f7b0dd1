#pragma once
// The whole project's review (researchers review IoU per sequence): every sequence and label
// set with its mean and pooled IoU, precision, recall, review progress and the scans still to
// look at, the same table `dynalabel-cli report` writes. A click opens that sequence and set.
#include <QDockWidget>

class QTableWidget;

namespace dynalabel::ui {

class ProjectSession;

class OverviewDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit OverviewDock(ProjectSession& session, QWidget* parent = nullptr);
  /// Re-reads the project (after an evaluation or a review).
  void refresh();
  int rows() const;
  QString cell(int row, int column) const;
  /// Opens the sequence and set of a row, at the first scan still to look at.
  void openRow(int row);

 private:
  ProjectSession& session_;
  QTableWidget* table_ = nullptr;
};

}  // namespace dynalabel::ui
