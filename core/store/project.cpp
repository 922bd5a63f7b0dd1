#include "core/store/project.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/schema.hpp"

namespace dynalabel::store {
namespace fs = std::filesystem;
namespace {

Database openDatabase(const std::string& path, Project::Mode mode) {
  if (mode != Project::Mode::CreateOrOpen && !fs::exists(path))
    failInFile(path, "no such project file");
  if (fs::exists(path) && !fs::is_regular_file(path)) failInFile(path, "not a project file");
  const auto access = mode == Project::Mode::ReadOnly       ? Database::Access::ReadOnly
                      : mode == Project::Mode::CreateOrOpen ? Database::Access::ReadWriteCreate
                                                            : Database::Access::ReadWrite;
  Database db(path, access);
  if (access != Database::Access::ReadOnly) {
    // WAL: readers never block the writer; one transaction per action keeps commits durable.
    Statement wal(db, "PRAGMA journal_mode = WAL");
    if (wal.step() && wal.text(0) != "wal")
      failInFile(path, "cannot switch the project to WAL mode");
    db.exec("PRAGMA synchronous = NORMAL");
  }
  db.exec("PRAGMA foreign_keys = ON");
  return db;
}

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  for (std::size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  return h;
}

LabelSetRecord readSet(const Statement& q) {
  LabelSetRecord r;
  r.id = q.int64(0);
  r.sequence_id = q.int64(1);
  r.kind = parseLabelSetKind(q.text(2));
  r.name = q.text(3);
  r.parent_id = q.optionalInt64(4);
  r.author = q.text(5);
  r.params = q.text(6);
  r.created_at = q.text(7);
  r.model_id = q.optionalInt64(8);
  return r;
}

constexpr const char* kSetColumns =
    "id, sequence_id, kind, name, parent_id, author, params, created_at, model_id";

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

std::string toString(LabelSetKind kind) {
  switch (kind) {
    case LabelSetKind::GroundTruth:
      return "ground_truth";
    case LabelSetKind::Auto:
      return "auto";
    case LabelSetKind::Model:
      return "model";
    case LabelSetKind::Manual:
      return "manual";
  }
  return "auto";
}

LabelSetKind parseLabelSetKind(const std::string& name) {
  if (name == "ground_truth") return LabelSetKind::GroundTruth;
  if (name == "auto") return LabelSetKind::Auto;
  if (name == "model") return LabelSetKind::Model;
  if (name == "manual") return LabelSetKind::Manual;
  fail("unknown label set kind '" + name + "' (expected ground_truth, auto, model or manual)");
}

std::string toString(ReviewStatus status) {
  switch (status) {
    case ReviewStatus::Todo:
      return "todo";
    case ReviewStatus::InReview:
      return "in_review";
    case ReviewStatus::Accepted:
      return "accepted";
    case ReviewStatus::Rejected:
      return "rejected";
  }
  return "todo";
}

ReviewStatus parseReviewStatus(const std::string& name) {
  if (name == "todo") return ReviewStatus::Todo;
  if (name == "in_review") return ReviewStatus::InReview;
  if (name == "accepted") return ReviewStatus::Accepted;
  if (name == "rejected") return ReviewStatus::Rejected;
  fail("unknown review status '" + name + "' (expected todo, in_review, accepted or rejected)");
}

std::string fingerprint(const Sequence& sequence) {
  std::uint64_t h = 1469598103934665603ULL;
  const std::size_t n = sequence.size();
  h = fnv1a(h, &n, sizeof(n));
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t s = sequence.stamp(i);
    h = fnv1a(h, &s, sizeof(s));
  }
  for (std::size_t i : {std::size_t{0}, n - 1}) {
    if (i >= n) continue;
    const Scan scan = sequence.readScan(i);
    h = fnv1a(h, scan.xyz.data(), scan.xyz.size() * sizeof(Eigen::Vector3f));
    h = fnv1a(h, scan.intensity.data(), scan.intensity.size() * sizeof(float));
  }
  std::ostringstream out;
  out << std::hex << h;
  return out.str();
}

Project::Project(const std::string& path, Mode mode) : db_(openDatabase(path, mode)) {
  migrate(db_);
}

int Project::schemaVersion() {
  return schemaVersionOf(db_);
}

bool Project::integrityOk() {
  Statement q(db_, "PRAGMA integrity_check");
  return q.step() && q.text(0) == "ok";
}

std::int64_t Project::addSequence(const Sequence& sequence, const std::string& location) {
  const std::string path = fs::absolute(sequence.info().path).lexically_normal().string();
  if (auto existing = findSequence(path)) return existing->id;
  const std::string checksum = fingerprint(sequence);
  Transaction t(db_);
  Statement insert(db_,
                   "INSERT INTO sequences(path, checksum, format, sensor, location, scan_count) "
                   "VALUES (?,?,?,?,?,?)");
  insert.bind(1, path)
      .bind(2, checksum)
      .bind(3, sequence.info().format)
      .bind(4, sequence.info().sensor);
  insert.bind(5, location).bind(6, sequence.size()).run();
  const std::int64_t id = db_.lastInsertId();
  Statement scan(db_, "INSERT INTO scans(sequence_id, idx, stamp_ns) VALUES (?,?,?)");
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    scan.bind(1, id).bind(2, i).bind(3, sequence.stamp(i)).run();
    scan.reset();
  }
  t.commit();
  return id;
}

std::vector<SequenceRecord> Project::sequences() {
  std::vector<SequenceRecord> out;
  Statement q(db_,
              "SELECT id, path, checksum, format, sensor, location, scan_count, created_at FROM "
              "sequences ORDER BY id");
  while (q.step())
    out.push_back({q.int64(0), q.text(1), q.text(2), q.text(3), q.text(4), q.text(5),
                   static_cast<std::size_t>(q.int64(6)), q.text(7)});
  return out;
}

SequenceRecord Project::sequence(std::int64_t id) {
  for (auto& s : sequences())
    if (s.id == id) return s;
  failInFile(path(), "no sequence " + std::to_string(id));
}

std::optional<SequenceRecord> Project::findSequence(const std::string& sequence_path) {
  const std::string p = fs::absolute(sequence_path).lexically_normal().string();
  for (auto& s : sequences())
    if (s.path == p) return s;
  return std::nullopt;
}

std::vector<std::int64_t> Project::scanStamps(std::int64_t sequence_id) {
  std::vector<std::int64_t> out;
  Statement q(db_, "SELECT stamp_ns FROM scans WHERE sequence_id = ? ORDER BY idx");
  q.bind(1, sequence_id);
  while (q.step()) out.push_back(q.int64(0));
  return out;
}

std::int64_t Project::createLabelSet(std::int64_t sequence_id, LabelSetKind kind,
                                     const std::string& name, const std::string& author,
                                     const std::string& params_json,
                                     std::optional<std::int64_t> parent,
                                     std::optional<std::int64_t> model) {
  sequence(sequence_id);
  if (parent) requireSet(*parent);
  Transaction t(db_);
  Statement q(db_,
              "INSERT INTO label_sets(sequence_id, kind, name, parent_id, author, params, "
              "model_id) VALUES (?,?,?,?,?,?,?)");
  q.bind(1, sequence_id).bind(2, toString(kind)).bind(3, name).bind(4, parent).bind(5, author);
  q.bind(6, params_json.empty() ? std::string("{}") : params_json).bind(7, model).run();
  const std::int64_t id = db_.lastInsertId();
  t.commit();
  return id;
}

std::int64_t Project::createManualSet(std::int64_t parent, const std::string& author,
                                      const std::string& name) {
  const LabelSetRecord p = labelSet(parent);
  const nlohmann::json params = {{"copy_of", parent}};
  return createLabelSet(p.sequence_id, LabelSetKind::Manual,
                        name.empty() ? "manual edits of " + p.name : name, author, params.dump(),
                        parent);
}

std::vector<LabelSetRecord> Project::labelSets(std::optional<std::int64_t> sequence_id) {
  std::vector<LabelSetRecord> out;
  Statement q(db_, std::string("SELECT ") + kSetColumns +
                       " FROM label_sets WHERE ?1 IS NULL OR sequence_id = ?1 ORDER BY id");
  q.bind(1, sequence_id);
  while (q.step()) out.push_back(readSet(q));
  return out;
}

LabelSetRecord Project::labelSet(std::int64_t id) {
  Statement q(db_, std::string("SELECT ") + kSetColumns + " FROM label_sets WHERE id = ?");
  q.bind(1, id);
  if (!q.step()) failInFile(path(), "no label set " + std::to_string(id));
  return readSet(q);
}

void Project::requireSet(std::int64_t set) {
  labelSet(set);
}

void Project::deleteLabelSet(std::int64_t id) {
  requireSet(id);
  Statement children(db_, "SELECT count(*) FROM label_sets WHERE parent_id = ?");
  children.bind(1, id);
  if (children.step() && children.int64(0) > 0)
    failInFile(path(), "label set " + std::to_string(id) +
                           " has manual sets built on it; delete those first");
  Transaction t(db_);
  Statement q(db_, "DELETE FROM label_sets WHERE id = ?");
  q.bind(1, id).run();
  t.commit();
}

void Project::updateLabelSetParams(std::int64_t id, const std::string& params_json) {
  requireSet(id);
  Transaction t(db_);
  Statement q(db_, "UPDATE label_sets SET params = ? WHERE id = ?");
  q.bind(1, params_json).bind(2, id).run();
  t.commit();
}

void Project::writeOwnLabels(std::int64_t set, std::size_t scan, const Labels& labels) {
  const auto blob = encodeLabels(labels);
  Statement q(
      db_,
      "INSERT INTO labels(set_id, scan, revision, points, data) VALUES (?1, ?2, 1, ?3, ?4) "
      "ON CONFLICT(set_id, scan) DO UPDATE SET revision = revision + 1, points = ?3, data = ?4");
  q.bind(1, set).bind(2, scan).bind(3, labels.size()).bindBlob(4, blob.data(), blob.size()).run();
}

void Project::storeLabels(std::int64_t set, std::size_t scan, const Labels& labels) {
  Transaction t(db_);
  writeOwnLabels(set, scan, labels);
  t.commit();
}

std::optional<Labels> Project::loadLabels(std::int64_t set, std::size_t scan) {
  std::optional<std::int64_t> current = set;
  for (int depth = 0; current && depth < 64; ++depth) {
    Statement q(db_, "SELECT data FROM labels WHERE set_id = ? AND scan = ?");
    q.bind(1, *current).bind(2, scan);
    if (q.step())
      return decodeLabels(q.blob(0), path() + ": labels of set " + std::to_string(*current) +
                                         ", scan " + std::to_string(scan));
    Statement parent(db_, "SELECT parent_id FROM label_sets WHERE id = ?");
    parent.bind(1, *current);
    current = parent.step() ? parent.optionalInt64(0) : std::nullopt;
  }
  return std::nullopt;
}

bool Project::hasOwnLabels(std::int64_t set, std::size_t scan) {
  Statement q(db_, "SELECT 1 FROM labels WHERE set_id = ? AND scan = ?");
  q.bind(1, set).bind(2, scan);
  return q.step();
}

std::size_t Project::labelRevision(std::int64_t set, std::size_t scan) {
  Statement q(db_, "SELECT revision FROM labels WHERE set_id = ? AND scan = ?");
  q.bind(1, set).bind(2, scan);
  return q.step() ? static_cast<std::size_t>(q.int64(0)) : 0;
}

std::vector<std::size_t> Project::scansWithOwnLabels(std::int64_t set) {
  std::vector<std::size_t> out;
  Statement q(db_, "SELECT scan FROM labels WHERE set_id = ? ORDER BY scan");
  q.bind(1, set);
  while (q.step()) out.push_back(static_cast<std::size_t>(q.int64(0)));
  return out;
}

void Project::storeFlags(std::int64_t set, std::size_t scan,
                         const std::vector<std::uint8_t>& flags) {
  // Flags are labels with a narrower range: the same run-length codec fits them.
  const auto blob = encodeLabels(Labels(flags.begin(), flags.end()));
  Transaction t(db_);
  Statement q(db_, "INSERT OR REPLACE INTO label_flags(set_id, scan, data) VALUES (?,?,?)");
  q.bind(1, set).bind(2, scan).bindBlob(3, blob.data(), blob.size()).run();
  t.commit();
}

std::optional<std::vector<std::uint8_t>> Project::loadFlags(std::int64_t set, std::size_t scan) {
  Statement q(db_, "SELECT data FROM label_flags WHERE set_id = ? AND scan = ?");
  q.bind(1, set).bind(2, scan);
  if (!q.step()) return std::nullopt;
  const Labels values = decodeLabels(q.blob(0), path() + ": flags of set " + std::to_string(set));
  return std::vector<std::uint8_t>(values.begin(), values.end());
}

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

void Project::setReview(std::int64_t sequence_id, std::size_t scan, ReviewStatus status,
                        const std::string& reviewer, const std::string& comment) {
  Transaction t(db_);
  Statement q(
      db_,
      "INSERT INTO reviews(sequence_id, scan, status, reviewer, comment) VALUES (?1, ?2, ?3, ?4, "
      "?5) "
      "ON CONFLICT(sequence_id, scan) DO UPDATE SET status = ?3, reviewer = ?4, comment = ?5, "
      "time = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')");
  q.bind(1, sequence_id)
      .bind(2, scan)
      .bind(3, toString(status))
      .bind(4, reviewer)
      .bind(5, comment)
      .run();
  t.commit();
}

ReviewRecord Project::review(std::int64_t sequence_id, std::size_t scan) {
  Statement q(db_,
              "SELECT scan, status, reviewer, comment, time FROM reviews WHERE sequence_id = ? AND "
              "scan = ?");
  q.bind(1, sequence_id).bind(2, scan);
  if (!q.step()) return {scan, ReviewStatus::Todo, "", "", ""};
  return {static_cast<std::size_t>(q.int64(0)), parseReviewStatus(q.text(1)), q.text(2), q.text(3),
          q.text(4)};
}

std::vector<ReviewRecord> Project::reviews(std::int64_t sequence_id) {
  std::vector<ReviewRecord> out;
  Statement q(db_,
              "SELECT scan, status, reviewer, comment, time FROM reviews WHERE sequence_id = ? "
              "ORDER BY scan");
  q.bind(1, sequence_id);
  while (q.step())
    out.push_back({static_cast<std::size_t>(q.int64(0)), parseReviewStatus(q.text(1)), q.text(2),
                   q.text(3), q.text(4)});
  return out;
}

void Project::storeMetrics(std::int64_t pred_set, std::int64_t truth_set,
                           const evaluation::SequenceMetrics& m, const std::string& protocol_json) {
  requireSet(pred_set);
  requireSet(truth_set);
  Transaction t(db_);
  Statement clear(db_, "DELETE FROM metrics WHERE pred_set = ? AND truth_set = ?");
  clear.bind(1, pred_set).bind(2, truth_set).run();
  Statement q(db_,
              "INSERT INTO metrics(pred_set, truth_set, scan, iou, precision, recall, tp, fp, fn, "
              "protocol) "
              "VALUES (?,?,?,?,?,?,?,?,?,?)");
  auto insert = [&](std::optional<std::int64_t> scan, const evaluation::Confusion& c) {
    q.bind(1, pred_set)
        .bind(2, truth_set)
        .bind(3, scan)
        .bind(4, c.iou())
        .bind(5, c.precision())
        .bind(6, c.recall());
    q.bind(7, static_cast<std::int64_t>(c.tp))
        .bind(8, static_cast<std::int64_t>(c.fp))
        .bind(9, static_cast<std::int64_t>(c.fn));
    q.bind(10, protocol_json).run();
    q.reset();
  };
  for (const auto& s : m.scans) insert(static_cast<std::int64_t>(s.scan), s.confusion);
  insert(std::nullopt, m.pooled);
  t.commit();
}

std::vector<MetricRecord> Project::metrics(std::int64_t pred_set, std::int64_t truth_set) {
  std::vector<MetricRecord> out;
  Statement q(db_,
              "SELECT scan, iou, precision, recall, tp, fp, fn, protocol, time FROM metrics "
              "WHERE pred_set = ? AND truth_set = ? ORDER BY scan IS NULL, scan");
  q.bind(1, pred_set).bind(2, truth_set);
  while (q.step()) {
    MetricRecord r;
    if (!q.isNull(0)) r.scan = static_cast<std::size_t>(q.int64(0));
    r.iou = q.real(1);
    r.precision = q.real(2);
    r.recall = q.real(3);
    r.tp = static_cast<std::uint64_t>(q.int64(4));
    r.fp = static_cast<std::uint64_t>(q.int64(5));
    r.fn = static_cast<std::uint64_t>(q.int64(6));
    r.protocol = q.text(7);
    r.time = q.text(8);
    out.push_back(r);
  }
  return out;
}

std::int64_t Project::storeTrajectory(std::int64_t sequence_id, const std::string& name,
                                      const std::string& kind,
                                      std::optional<std::int64_t> label_set,
                                      const Trajectory& trajectory,
                                      const std::string& params_json) {
  Transaction t(db_);
  Statement q(db_,
              "INSERT INTO trajectories(sequence_id, name, kind, label_set_id, params, tum) VALUES "
              "(?,?,?,?,?,?)");
  q.bind(1, sequence_id).bind(2, name).bind(3, kind).bind(4, label_set);
  q.bind(5, params_json.empty() ? std::string("{}") : params_json)
      .bind(6, io::formatTumTrajectory(trajectory))
      .run();
  const std::int64_t id = db_.lastInsertId();
  t.commit();
  return id;
}

std::vector<TrajectoryRecord> Project::trajectories(std::int64_t sequence_id) {
  std::vector<TrajectoryRecord> out;
  Statement q(
      db_,
      "SELECT id, sequence_id, name, kind, params, created_at, label_set_id FROM trajectories "
      "WHERE sequence_id = ? ORDER BY id");
  q.bind(1, sequence_id);
  while (q.step())
    out.push_back(
        {q.int64(0), q.int64(1), q.text(2), q.text(3), q.text(4), q.text(5), q.optionalInt64(6)});
  return out;
}

Trajectory Project::loadTrajectory(std::int64_t id) {
  Statement q(db_, "SELECT tum FROM trajectories WHERE id = ?");
  q.bind(1, id);
  if (!q.step()) failInFile(path(), "no trajectory " + std::to_string(id));
  return io::parseTumTrajectory(q.text(0), path() + " (trajectory " + std::to_string(id) + ")");
}

std::int64_t Project::createJob(const std::string& kind, const std::string& params_json) {
  Transaction t(db_);
  Statement q(db_, "INSERT INTO jobs(kind, state, params) VALUES (?, 'queued', ?)");
  q.bind(1, kind).bind(2, params_json.empty() ? std::string("{}") : params_json).run();
  const std::int64_t id = db_.lastInsertId();
  t.commit();
  return id;
}

void Project::updateJob(std::int64_t id, const std::string& state, double progress,
                        const std::string& message, const std::string& error,
                        const std::string& result_json) {
  Transaction t(db_);
  Statement q(db_,
              "UPDATE jobs SET state = ?, progress = ?, message = ?, error = ?, result = ?, "
              "updated_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?");
  q.bind(1, state).bind(2, progress).bind(3, message).bind(4, error);
  q.bind(5, result_json.empty() ? std::string("{}") : result_json).bind(6, id).run();
  t.commit();
}

JobRecord Project::job(std::int64_t id) {
  for (auto& j : jobs())
    if (j.id == id) return j;
  failInFile(path(), "no job " + std::to_string(id));
}

std::vector<JobRecord> Project::jobs() {
  std::vector<JobRecord> out;
  Statement q(
      db_,
      "SELECT id, kind, state, message, error, params, result, progress FROM jobs ORDER BY id");
  while (q.step())
    out.push_back(
        {q.int64(0), q.text(1), q.text(2), q.text(3), q.text(4), q.text(5), q.text(6), q.real(7)});
  return out;
}

std::int64_t Project::registerModel(const std::string& model_path, const std::string& variant,
                                    const std::string& metadata_json) {
  Transaction t(db_);
  Statement q(db_, "INSERT INTO models(path, variant, metadata) VALUES (?,?,?)");
  q.bind(1, fs::absolute(model_path).lexically_normal().string())
      .bind(2, variant)
      .bind(3, metadata_json)
      .run();
  const std::int64_t id = db_.lastInsertId();
  t.commit();
  return id;
}

}  // namespace dynalabel::store
