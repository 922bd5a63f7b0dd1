#include "core/store/project.hpp"

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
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

}  // namespace dynalabel::store
