#include "core/store/project.hpp"

#include <algorithm>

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
  e.group_id = q.int64(8);
  return e;
}

constexpr const char* kEditColumns =
    "id, set_id, scan, author, time, description, points, undone, COALESCE(group_id, id)";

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
  return applyEdits(set, {{scan, indices, new_labels}}, author, description);
}

std::int64_t Project::applyEdits(std::int64_t set, const std::vector<ScanEdit>& edits,
                                 const std::string& author, const std::string& description) {
  const LabelSetRecord s = labelSet(set);
  if (s.kind != LabelSetKind::Manual)
    failInFile(path(), "label set " + std::to_string(set) + " is '" + toString(s.kind) +
                           "': edits go to a manual set (create one on top of it)");
  for (const auto& e : edits)
    if (e.new_labels.size() != 1 && e.new_labels.size() != e.indices.size())
      fail("an edit needs one new label, or one per point");
  Transaction t(db_);
  Statement insert(db_,
                   "INSERT INTO edits(set_id, scan, author, description, points, changes, "
                   "group_id) VALUES (?,?,?,?,?,?,?)");
  std::int64_t group = 0;
  for (const auto& edit : edits) {
    auto labels = loadLabels(set, edit.scan);
    if (!labels)
      failInFile(path(), "set " + std::to_string(set) + " has no labels for scan " +
                             std::to_string(edit.scan));
    std::vector<PointChange> changes;
    changes.reserve(edit.indices.size());
    for (std::size_t k = 0; k < edit.indices.size(); ++k) {
      const std::uint32_t i = edit.indices[k];
      if (i >= labels->size())
        fail("point " + std::to_string(i) + " is outside scan " + std::to_string(edit.scan));
      const Label after = edit.new_labels.size() == 1 ? edit.new_labels[0] : edit.new_labels[k];
      if ((*labels)[i] == after) continue;
      changes.push_back({i, (*labels)[i], after});
      (*labels)[i] = after;
    }
    if (changes.empty()) continue;
    if (group == 0) {
      // A new edit ends the redo branch, like any undo stack.
      Statement drop(db_, "DELETE FROM edits WHERE set_id = ? AND undone = 1");
      drop.bind(1, set).run();
    }
    writeOwnLabels(set, edit.scan, *labels);
    const auto blob = encodeChanges(changes);
    insert.bind(1, set).bind(2, edit.scan).bind(3, author).bind(4, description);
    insert.bind(5, changes.size()).bindBlob(6, blob.data(), blob.size());
    insert.bind(7, group ? std::optional<std::int64_t>(group) : std::nullopt).run();
    insert.reset();
    if (group == 0) group = db_.lastInsertId();
  }
  if (group == 0) return 0;
  t.commit();
  return group;
}

std::optional<EditRecord> Project::undo(std::int64_t set) {
  return step(set, false);
}

std::optional<EditRecord> Project::redo(std::int64_t set) {
  return step(set, true);
}

std::optional<EditRecord> Project::step(std::int64_t set, bool forward) {
  Transaction t(db_);
  // Undo: the newest step still applied; redo: the oldest undone one.
  Statement q(db_, std::string("SELECT ") + kEditColumns + " FROM edits WHERE set_id = ? AND " +
                       (forward ? "undone = 1 ORDER BY id ASC" : "undone = 0 ORDER BY id DESC") +
                       " LIMIT 1");
  q.bind(1, set);
  if (!q.step()) return std::nullopt;
  const std::int64_t group = readEdit(q).group_id;
  Statement members(db_, std::string("SELECT ") + kEditColumns +
                             " FROM edits WHERE set_id = ? AND COALESCE(group_id, id) = ? ORDER BY "
                             "id " +
                             (forward ? "ASC" : "DESC"));
  members.bind(1, set).bind(2, group);
  std::vector<EditRecord> edits;
  while (members.step()) edits.push_back(readEdit(members));
  Statement mark(db_, "UPDATE edits SET undone = ? WHERE id = ?");
  for (const EditRecord& e : edits) {
    applyChanges(set, e.scan, editChanges(e.id), forward);
    mark.bind(1, forward ? 0 : 1).bind(2, e.id).run();
    mark.reset();
  }
  t.commit();
  // The step as its first edit, with every scan it touched in edit order.
  if (!forward) std::reverse(edits.begin(), edits.end());
  EditRecord first = edits.front();
  for (const EditRecord& e : edits) first.group_scans.push_back(e.scan);
  first.undone = !forward;
  return first;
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
