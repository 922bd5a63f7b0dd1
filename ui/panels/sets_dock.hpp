#pragma once
// Sequences of the project and their label sets: which set is shown, which one it is compared
// with, and the actions that add sequences and run the labeler.
#include <QDockWidget>

class QTreeWidget;
class QComboBox;
class QPushButton;

namespace dynalabel::ui {

class ProjectSession;

class SetsDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit SetsDock(ProjectSession& session, QWidget* parent = nullptr);
  void refresh();

 signals:
  void addSequenceRequested();
  void runLabelerRequested();
  /// The user chose a set to compare with (0: none).
  void compareChosen(std::int64_t set);

 private:
  ProjectSession& session_;
  QTreeWidget* tree_ = nullptr;
  QComboBox* compare_ = nullptr;
  bool refreshing_ = false;
};

}  // namespace dynalabel::ui
