#include "core/store/project.hpp"

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"

namespace dynalabel::store {
namespace {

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

}  // namespace

std::int64_t Project::createLabelSet(std::int64_t sequence_id, LabelSetKind kind,
                                     const std::string& name, const std::string& author,
                                     const std::string& params_json,
                                     std::optional<std::int64_t> parent,
                                     std::optional<std::int64_t> model) {
  sequence(sequence_id);
  if (parent) requireSet(*parent);
  Transaction t(db_);
  const std::int64_t id =
      insertLabelSet(sequence_id, kind, name, author, params_json, parent, model);
  t.commit();
  return id;
}

std::int64_t Project::insertLabelSet(std::int64_t sequence_id, LabelSetKind kind,
                                     const std::string& name, const std::string& author,
                                     const std::string& params_json,
                                     std::optional<std::int64_t> parent,
                                     std::optional<std::int64_t> model) {
  Statement q(db_,
              "INSERT INTO label_sets(sequence_id, kind, name, parent_id, author, params, "
              "model_id) VALUES (?,?,?,?,?,?,?)");
  q.bind(1, sequence_id).bind(2, toString(kind)).bind(3, name).bind(4, parent).bind(5, author);
  q.bind(6, params_json.empty() ? std::string("{}") : params_json).bind(7, model).run();
  return db_.lastInsertId();
}

std::int64_t Project::createManualSet(std::int64_t parent, const std::string& author,
                                      const std::string& name) {
  const LabelSetRecord p = labelSet(parent);
  const nlohmann::json params = {{"copy_of", parent}};
  Transaction t(db_);
  const std::int64_t id = insertLabelSet(
      p.sequence_id, LabelSetKind::Manual,
      name.empty() ? uniqueSetName(p.sequence_id, "manual edits of " + p.name) : name, author,
      params.dump(), parent, std::nullopt);
  // Until it is edited the copy scores what its parent scores: the review carries over.
  Statement copy(db_,
                 "INSERT INTO metrics(pred_set, truth_set, scan, iou, precision, recall, tp, fp, "
                 "fn, protocol, time) SELECT ?1, truth_set, scan, iou, precision, recall, tp, fp, "
                 "fn, protocol, time FROM metrics WHERE pred_set = ?2");
  copy.bind(1, id).bind(2, parent).run();
  Statement copy_bands(db_,
                       "INSERT INTO metric_bands(pred_set, truth_set, scan, from_m, to_m, tp, fp, "
                       "fn, tn) SELECT ?1, truth_set, scan, from_m, to_m, tp, fp, fn, tn FROM "
                       "metric_bands WHERE pred_set = ?2");
  copy_bands.bind(1, id).bind(2, parent).run();
  t.commit();
  return id;
}

std::string Project::uniqueSetName(std::int64_t sequence_id, const std::string& base) {
  const auto sets = labelSets(sequence_id);
  auto taken = [&](const std::string& name) {
    for (const auto& s : sets)
      if (s.name == name) return true;
    return false;
  };
  std::string name = base;
  for (int k = 2; taken(name); ++k) name = base + " " + std::to_string(k);
  return name;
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

void Project::storeTracks(std::int64_t set, const std::string& tracks_json) {
  requireSet(set);
  Transaction t(db_);
  Statement q(db_, "INSERT OR REPLACE INTO tracks(set_id, data) VALUES (?,?)");
  q.bind(1, set).bind(2, tracks_json).run();
  t.commit();
}

std::optional<std::string> Project::loadTracks(std::int64_t set) {
  Statement q(db_, "SELECT data FROM tracks WHERE set_id = ?");
  q.bind(1, set);
  if (!q.step()) return std::nullopt;
  return q.text(0);
}

void Project::storeTrackPoints(std::int64_t set, std::size_t scan,
                               const std::vector<std::int32_t>& track) {
  // Track ids shifted by one (0: none) compress like labels: long runs of "none".
  Labels shifted(track.size());
  for (std::size_t i = 0; i < track.size(); ++i) shifted[i] = static_cast<Label>(track[i] + 1);
  const auto blob = encodeLabels(shifted);
  Transaction t(db_);
  Statement q(db_, "INSERT OR REPLACE INTO track_points(set_id, scan, data) VALUES (?,?,?)");
  q.bind(1, set).bind(2, scan).bindBlob(3, blob.data(), blob.size()).run();
  t.commit();
}

std::optional<std::vector<std::int32_t>> Project::loadTrackPoints(std::int64_t set,
                                                                  std::size_t scan) {
  Statement q(db_, "SELECT data FROM track_points WHERE set_id = ? AND scan = ?");
  q.bind(1, set).bind(2, scan);
  if (!q.step()) return std::nullopt;
  const Labels shifted =
      decodeLabels(q.blob(0), path() + ": track points of set " + std::to_string(set));
  std::vector<std::int32_t> track(shifted.size());
  for (std::size_t i = 0; i < shifted.size(); ++i)
    track[i] = static_cast<std::int32_t>(shifted[i]) - 1;
  return track;
}

}  // namespace dynalabel::store
