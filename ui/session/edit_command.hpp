#pragma once
// One journalled step on the Qt undo stack: an edit of one scan, or of several at once (along a
// track, in the aggregated view). The journal in the project is the truth: undo and redo go
// through it, so they also work for steps made before a restart.
#include <cstdint>
#include <vector>

#include <QUndoCommand>

#include "core/store/project.hpp"

namespace dynalabel::ui {

class ProjectSession;

class EditCommand : public QUndoCommand {
 public:
  /// A new step, applied when the stack first runs redo().
  EditCommand(ProjectSession& session, std::int64_t set, std::vector<store::ScanEdit> edits,
              const QString& text);
  /// A step already in the journal (rebuilding the stack after opening a project), with the
  /// scans it touched.
  EditCommand(ProjectSession& session, std::int64_t set, std::int64_t step_id,
              std::vector<std::size_t> scans, const QString& text);

  void undo() override;
  void redo() override;
  std::int64_t stepId() const { return step_id_; }
  const std::vector<std::size_t>& scans() const { return scans_; }
  /// While set, undo()/redo() only move the stack's index (the journal is already there).
  static bool replaying;

 private:
  ProjectSession& session_;
  std::int64_t set_;
  std::vector<store::ScanEdit> edits_;
  std::vector<std::size_t> scans_;
  std::int64_t step_id_ = 0;
};

}  // namespace dynalabel::ui
