#include "ui/session/edit_command.hpp"

#include <QVariant>

#include "ui/session/project_session.hpp"

namespace dynalabel::ui {

bool EditCommand::replaying = false;

EditCommand::EditCommand(ProjectSession& session, std::int64_t set,
                         std::vector<store::ScanEdit> edits, const QString& text)
    : QUndoCommand(text), session_(session), set_(set), edits_(std::move(edits)) {
  for (const auto& e : edits_) scans_.push_back(e.scan);
}

EditCommand::EditCommand(ProjectSession& session, std::int64_t set, std::int64_t step_id,
                         std::vector<std::size_t> scans, const QString& text)
    : QUndoCommand(text),
      session_(session),
      set_(set),
      scans_(std::move(scans)),
      step_id_(step_id) {}

void EditCommand::redo() {
  if (replaying) return;
  auto& project = session_.project();
  if (step_id_ == 0) {
    step_id_ = project.applyEdits(
        set_, edits_, session_.property("author").toString().toStdString(), text().toStdString());
    edits_.clear();  // the journal holds them now
    if (step_id_ == 0) {
      setObsolete(true);  // nothing changed: keep it off the stack
      return;
    }
  } else {
    project.redo(set_);
  }
  session_.labelsEdited(set_, scans_);
}

void EditCommand::undo() {
  if (replaying) return;
  session_.project().undo(set_);
  session_.labelsEdited(set_, scans_);
}

}  // namespace dynalabel::ui
