#include "core/store/project.hpp"

#include "core/common/error.hpp"

namespace dynalabel::store {
namespace {

EditRecord readEdit(const Statement& q) {
  EditRecord e;
  e.id = q.int64(0);
  e.set_id = q.int64(1);
  e.scan = static_cast<std::size_t>(q.int64(2));
  e.author = q.text(3);
  e.time = q.text(4);
  e.description = q.text(5);
  e.points = static_cast<std::size_t>(q.int64(6));
  e.undone = q.int64(7) != 0;
  return e;
}

constexpr const char* kEditColumns = "id, set_id, scan, author, time, description, points, undone";

}  // namespace

void Project::applyChanges(std::int64_t set, std::size_t scan,
                           const std::vector<PointChange>& changes, bool forward) {
  auto labels = loadLabels(set, scan);
  if (!labels)
    failInFile(path(),
               "set " + std::to_string(set) + " has no labels for scan " + std::to_string(scan));
  for (const auto& c : changes) {
    if (c.index >= labels->size())
      failInFile(path(), "edit refers to point " + std::to_string(c.index) + " beyond the scan");
    (*labels)[c.index] = forward ? c.after : c.before;
  }
  writeOwnLabels(set, scan, *labels);
}

std::int64_t Project::applyEdit(std::int64_t set, std::size_t scan,
                                const std::vector<std::uint32_t>& indices,
                                const std::vector<Label>& new_labels, const std::string& author,
                                const std::string& description) {
  const LabelSetRecord s = labelSet(set);
  if (s.kind != LabelSetKind::Manual)
    failInFile(path(), "label set " + std::to_string(set) + " is '" + toString(s.kind) +
                           "': edits go to a manual set (create one on top of it)");
  if (new_labels.size() != 1 && new_labels.size() != indices.size())
    fail("an edit needs one new label, or one per point");
  Transaction t(db_);
  auto labels = loadLabels(set, scan);
  if (!labels)
    failInFile(path(),
               "set " + std::to_string(set) + " has no labels for scan " + std::to_string(scan));
  std::vector<PointChange> changes;
  changes.reserve(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const std::uint32_t i = indices[k];
    if (i >= labels->size())
      fail("point " + std::to_string(i) + " is outside scan " + std::to_string(scan));
    const Label after = new_labels.size() == 1 ? new_labels[0] : new_labels[k];
    if ((*labels)[i] == after) continue;
    changes.push_back({i, (*labels)[i], after});
    (*labels)[i] = after;
  }
  if (changes.empty()) return 0;
  // A new edit ends the redo branch, like any undo stack.
  Statement drop(db_, "DELETE FROM edits WHERE set_id = ? AND undone = 1");
  drop.bind(1, set).run();
  writeOwnLabels(set, scan, *labels);
  const auto blob = encodeChanges(changes);
  Statement q(
      db_,
      "INSERT INTO edits(set_id, scan, author, description, points, changes) VALUES (?,?,?,?,?,?)");
  q.bind(1, set).bind(2, scan).bind(3, author).bind(4, description).bind(5, changes.size());
  q.bindBlob(6, blob.data(), blob.size()).run();
  const std::int64_t id = db_.lastInsertId();
  t.commit();
  return id;
}

std::optional<EditRecord> Project::undo(std::int64_t set) {
  Transaction t(db_);
  Statement q(db_, std::string("SELECT ") + kEditColumns +
                       " FROM edits WHERE set_id = ? AND undone = 0 ORDER BY id DESC LIMIT 1");
  q.bind(1, set);
  if (!q.step()) return std::nullopt;
  EditRecord e = readEdit(q);
  applyChanges(set, e.scan, editChanges(e.id), false);
  Statement mark(db_, "UPDATE edits SET undone = 1 WHERE id = ?");
  mark.bind(1, e.id).run();
  t.commit();
  e.undone = true;
  return e;
}

std::optional<EditRecord> Project::redo(std::int64_t set) {
  Transaction t(db_);
  Statement q(db_, std::string("SELECT ") + kEditColumns +
                       " FROM edits WHERE set_id = ? AND undone = 1 ORDER BY id ASC LIMIT 1");
  q.bind(1, set);
  if (!q.step()) return std::nullopt;
  EditRecord e = readEdit(q);
  applyChanges(set, e.scan, editChanges(e.id), true);
  Statement mark(db_, "UPDATE edits SET undone = 0 WHERE id = ?");
  mark.bind(1, e.id).run();
  t.commit();
  e.undone = false;
  return e;
}

std::vector<EditRecord> Project::history(std::int64_t set, std::optional<std::size_t> scan) {
  std::vector<EditRecord> out;
  Statement q(db_, std::string("SELECT ") + kEditColumns +
                       " FROM edits WHERE set_id = ?1 AND (?2 IS NULL OR scan = ?2) ORDER BY id");
  q.bind(1, set);
  if (scan)
    q.bind(2, *scan);
  else
    q.bindNull(2);
  while (q.step()) out.push_back(readEdit(q));
  return out;
}

std::vector<PointChange> Project::editChanges(std::int64_t edit_id) {
  Statement q(db_, "SELECT changes FROM edits WHERE id = ?");
  q.bind(1, edit_id);
  if (!q.step()) failInFile(path(), "no edit " + std::to_string(edit_id));
  return decodeChanges(q.blob(0), path() + ": edit " + std::to_string(edit_id));
}

std::vector<PointHistoryEntry> Project::pointHistory(std::int64_t set, std::size_t scan,
                                                     std::uint32_t index) {
  std::vector<PointHistoryEntry> out;
  for (const EditRecord& e : history(set, scan))
    for (const PointChange& c : editChanges(e.id))
      if (c.index == index)
        out.push_back({e.id, e.author, e.time, e.description, c.before, c.after, e.undone});
  return out;
}

}  // namespace dynalabel::store
