#pragma once
// The edit history of the set being edited (the project's journal): every edit with its author,
// undoable and redoable, also after a restart. Nothing needs saving: edits are stored as made.
#include <QDockWidget>

namespace dynalabel::ui {

class ProjectSession;

class HistoryDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit HistoryDock(ProjectSession& session, QWidget* parent = nullptr);
};

}  // namespace dynalabel::ui
