#include "ui/session/edit_command.hpp"

#include <QVariant>

#include "ui/session/project_session.hpp"

namespace dynalabel::ui {

bool EditCommand::replaying = false;

EditCommand::EditCommand(ProjectSession& session, std::int64_t set, std::size_t scan,
                         std::vector<std::uint32_t> points, Label label, const QString& text)
    : QUndoCommand(text),
      session_(session),
      set_(set),
      scan_(scan),
      points_(std::move(points)),
      label_(label) {}

EditCommand::EditCommand(ProjectSession& session, std::int64_t set, std::int64_t edit_id,
                         std::size_t scan, const QString& text)
    : QUndoCommand(text), session_(session), set_(set), scan_(scan), edit_id_(edit_id) {}

void EditCommand::redo() {
  if (replaying) return;
  auto& project = session_.project();
  if (edit_id_ == 0) {
    edit_id_ = project.applyEdit(set_, scan_, points_, {label_},
                                 session_.property("author").toString().toStdString(),
                                 text().toStdString());
    if (edit_id_ == 0) setObsolete(true);  // nothing changed: keep it off the stack
  } else {
    project.redo(set_);
  }
  session_.labelsEdited(set_, scan_);
}

void EditCommand::undo() {
  if (replaying) return;
  session_.project().undo(set_);
  session_.labelsEdited(set_, scan_);
}

}  // namespace dynalabel::ui
