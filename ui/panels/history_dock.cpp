#include "ui/panels/history_dock.hpp"

#include <QLabel>
#include <QUndoView>
#include <QVBoxLayout>

#include "ui/session/project_session.hpp"

namespace dynalabel::ui {

HistoryDock::HistoryDock(ProjectSession& session, QWidget* parent)
    : QDockWidget(tr("Edit history"), parent) {
  setObjectName("historyDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* view = new QUndoView(session.undoStack(), body);
  view->setEmptyLabel(tr("<original labels>"));
  layout->addWidget(view, 1);
  auto* note = new QLabel(tr("Every edit is saved in the project as you make it."), body);
  note->setWordWrap(true);
  layout->addWidget(note);
  setWidget(body);
}

}  // namespace dynalabel::ui
