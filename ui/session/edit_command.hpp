#pragma once
// One journalled edit on the Qt undo stack. The journal in the project is the truth: undo and
// redo go through it, so they also work for edits made before a restart.
#include <cstdint>
#include <vector>

#include <QUndoCommand>

#include "core/scan/labels.hpp"

namespace dynalabel::ui {

class ProjectSession;

class EditCommand : public QUndoCommand {
 public:
  /// A new edit, applied when the stack first runs redo().
  EditCommand(ProjectSession& session, std::int64_t set, std::size_t scan,
              std::vector<std::uint32_t> points, Label label, const QString& text);
  /// An edit already in the journal (rebuilding the stack after opening a project).
  EditCommand(ProjectSession& session, std::int64_t set, std::int64_t edit_id, std::size_t scan,
              const QString& text);

  void undo() override;
  void redo() override;
  std::int64_t editId() const { return edit_id_; }
  /// While set, undo()/redo() only move the stack's index (the journal is already there).
  static bool replaying;

 private:
  ProjectSession& session_;
  std::int64_t set_;
  std::size_t scan_;
  std::vector<std::uint32_t> points_;
  Label label_ = 0;
  std::int64_t edit_id_ = 0;
};

}  // namespace dynalabel::ui
