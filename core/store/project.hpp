#pragma once
// The project file (*.dlproj, SQLite): sequences by reference, every label set and its labels,
// the journal of manual edits (undo/redo across restarts), reviews, metrics, trajectories and
// jobs. One Project per thread; WAL mode lets a background job and the UI write concurrently.
// Every user action is one transaction: a committed edit survives a crash. The implementation
// is split by concept: project.cpp (file, sequences), project_label_sets.cpp (sets, labels,
// flags), project_journal.cpp (edits, undo, redo), project_reviews.cpp (reviews, metrics),
// project_runs.cpp (trajectories, jobs, models).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/evaluation/segmentation_metrics.hpp"
#include "core/geometry/trajectory.hpp"
#include "core/scan/labels.hpp"
#include "core/store/label_codec.hpp"
#include "core/store/sqlite.hpp"

namespace dynalabel {
class Sequence;
}

namespace dynalabel::store {

struct SequenceRecord {
  std::int64_t id = 0;
  std::string path, checksum, format, sensor, location;
  std::size_t scans = 0;
  std::string created_at;
};

enum class LabelSetKind { GroundTruth, Auto, Model, Manual };
std::string toString(LabelSetKind kind);
LabelSetKind parseLabelSetKind(const std::string& name);

struct LabelSetRecord {
  std::int64_t id = 0;
  std::int64_t sequence_id = 0;
  LabelSetKind kind = LabelSetKind::Auto;
  std::string name, author,
      params;  ///< params: JSON provenance (labeler config, training run, ...)
  std::optional<std::int64_t> parent_id;
  std::optional<std::int64_t> model_id;
  std::string created_at;
};

struct EditRecord {
  std::int64_t id = 0;
  std::int64_t set_id = 0;
  std::size_t scan = 0;
  std::string author, time, description;
  std::size_t points = 0;
  bool undone = false;
  /// The step it belongs to: edits of several scans at once share the id of the first.
  std::int64_t group_id = 0;
  /// undo() and redo(): every scan of the step, in edit order.
  std::vector<std::size_t> group_scans;
};

/// New labels for points of one scan: one label for all, or one per point.
struct ScanEdit {
  std::size_t scan = 0;
  std::vector<std::uint32_t> indices;
  std::vector<Label> new_labels;
};

struct PointHistoryEntry {
  std::int64_t edit_id = 0;
  std::string author, time, description;
  Label before = 0, after = 0;
  bool undone = false;
};

enum class ReviewStatus { Todo, InReview, Accepted, Rejected };
std::string toString(ReviewStatus status);
ReviewStatus parseReviewStatus(const std::string& name);

struct ReviewRecord {
  std::size_t scan = 0;
  ReviewStatus status = ReviewStatus::Todo;
  std::string reviewer, comment, time;
};

struct MetricRecord {
  std::optional<std::size_t> scan;  ///< nullopt: the sequence summary (pooled counts)
  double iou = 0, precision = 0, recall = 0;
  std::uint64_t tp = 0, fp = 0, fn = 0;
  std::string protocol, time;
};

struct TrajectoryRecord {
  std::int64_t id = 0;
  std::int64_t sequence_id = 0;
  std::string name, kind, params, created_at;
  std::optional<std::int64_t> label_set_id;
};

struct JobRecord {
  std::int64_t id = 0;
  std::string kind, state, message, error, params, result;
  double progress = 0.0;
};

class Project {
 public:
  enum class Mode { Open, CreateOrOpen, ReadOnly };
  /// Opens (and migrates) a project. Clear errors for a missing, damaged, locked, read-only or
  /// newer project file.
  Project(const std::string& path, Mode mode);
  Project(Project&&) noexcept = default;

  const std::string& path() const { return db_.path(); }
  int schemaVersion();
  bool integrityOk();
  Database& database() { return db_; }

  // Sequences
  /// Registers a sequence (path, fingerprint, scans and their stamps); returns its id. A path
  /// already registered returns the existing id.
  std::int64_t addSequence(const Sequence& sequence, const std::string& location);
  std::vector<SequenceRecord> sequences();
  SequenceRecord sequence(std::int64_t id);
  std::optional<SequenceRecord> findSequence(const std::string& path);
  std::vector<std::int64_t> scanStamps(std::int64_t sequence_id);

  // Label sets and labels
  std::int64_t createLabelSet(std::int64_t sequence_id, LabelSetKind kind, const std::string& name,
                              const std::string& author, const std::string& params_json,
                              std::optional<std::int64_t> parent = std::nullopt,
                              std::optional<std::int64_t> model = std::nullopt);
  /// A manual set that starts as a copy-on-write child of `parent`, with the parent's metrics
  /// (its labels are the parent's until edited); named "manual edits of <parent>" (made unique)
  /// unless `name` is given.
  std::int64_t createManualSet(std::int64_t parent, const std::string& author,
                               const std::string& name = {});
  std::vector<LabelSetRecord> labelSets(std::optional<std::int64_t> sequence_id = std::nullopt);
  /// `base`, or "base 2", "base 3" ...: a name no set of the sequence has yet.
  std::string uniqueSetName(std::int64_t sequence_id, const std::string& base);
  LabelSetRecord labelSet(std::int64_t id);
  void deleteLabelSet(std::int64_t id);
  void updateLabelSetParams(std::int64_t id, const std::string& params_json);
  /// Writes a set's own labels for one scan (one transaction unless `in_transaction`).
  void storeLabels(std::int64_t set, std::size_t scan, const Labels& labels);
  /// Labels of a scan: the set's own, else its parent's (copy-on-write), else nullopt.
  std::optional<Labels> loadLabels(std::int64_t set, std::size_t scan);
  bool hasOwnLabels(std::int64_t set, std::size_t scan);
  std::size_t labelRevision(std::int64_t set, std::size_t scan);
  std::vector<std::size_t> scansWithOwnLabels(std::int64_t set);
  /// The labeler's per-point flags (segmentation::flag bits) for an automatic set.
  void storeFlags(std::int64_t set, std::size_t scan, const std::vector<std::uint8_t>& flags);
  std::optional<std::vector<std::uint8_t>> loadFlags(std::int64_t set, std::size_t scan);

  /// The labeller's tracks of a set (tracks.json's content) and, per scan, each point's track id
  /// (-1: none). Sets without tracks (older projects, models) have none: nullopt.
  void storeTracks(std::int64_t set, const std::string& tracks_json);
  std::optional<std::string> loadTracks(std::int64_t set);
  void storeTrackPoints(std::int64_t set, std::size_t scan, const std::vector<std::int32_t>& track);
  std::optional<std::vector<std::int32_t>> loadTrackPoints(std::int64_t set, std::size_t scan);

  // The edit journal
  /// Sets `indices` to `new_labels` (one each, or one for all) in a manual set, journalled, in
  /// one transaction. Discards the redo branch. Returns the edit id (0 when nothing changed).
  std::int64_t applyEdit(std::int64_t set, std::size_t scan,
                         const std::vector<std::uint32_t>& indices,
                         const std::vector<Label>& new_labels, const std::string& author,
                         const std::string& description);
  /// Edits several scans as one step (one undo, one redo), in one transaction. Returns the
  /// step's id (0 when nothing changed).
  std::int64_t applyEdits(std::int64_t set, const std::vector<ScanEdit>& edits,
                          const std::string& author, const std::string& description);
  /// Reverts the newest step not yet undone (every scan of it); nullopt when there is none.
  std::optional<EditRecord> undo(std::int64_t set);
  /// Re-applies the oldest undone step; nullopt when there is none.
  std::optional<EditRecord> redo(std::int64_t set);
  std::vector<EditRecord> history(std::int64_t set, std::optional<std::size_t> scan = std::nullopt);
  std::vector<PointChange> editChanges(std::int64_t edit_id);
  std::vector<PointHistoryEntry> pointHistory(std::int64_t set, std::size_t scan,
                                              std::uint32_t index);

  // Reviews
  void setReview(std::int64_t sequence_id, std::size_t scan, ReviewStatus status,
                 const std::string& reviewer, const std::string& comment);
  ReviewRecord review(std::int64_t sequence_id, std::size_t scan);
  std::vector<ReviewRecord> reviews(std::int64_t sequence_id);

  // Metrics
  void storeMetrics(std::int64_t pred_set, std::int64_t truth_set,
                    const evaluation::SequenceMetrics& m, const std::string& protocol_json);
  std::vector<MetricRecord> metrics(std::int64_t pred_set, std::int64_t truth_set);
  /// The pair's counts by distance from the sensor, summed over its scans; empty unless every
  /// scan with metrics has them (metrics stored before the project kept them do not).
  std::vector<evaluation::RangeBandConfusion> pooledByRange(std::int64_t pred_set,
                                                            std::int64_t truth_set);
  /// The protocol (JSON) the metrics of a pair were counted under; nullopt without metrics.
  std::optional<std::string> metricProtocol(std::int64_t pred_set, std::int64_t truth_set);
  /// The sets `pred_set` has metrics against.
  std::vector<std::int64_t> metricTruthSets(std::int64_t pred_set);
  /// Replaces the metrics of the given scans and recounts the pooled summary from every scan's
  /// counts (after an edit changed a few scans' labels); `protocol_json` stays as stored.
  void updateScanMetrics(std::int64_t pred_set, std::int64_t truth_set,
                         const std::vector<evaluation::ScanMetrics>& scans);

  // Trajectories
  std::int64_t storeTrajectory(std::int64_t sequence_id, const std::string& name,
                               const std::string& kind, std::optional<std::int64_t> label_set,
                               const Trajectory& trajectory, const std::string& params_json);
  std::vector<TrajectoryRecord> trajectories(std::int64_t sequence_id);
  Trajectory loadTrajectory(std::int64_t id);

  // Jobs
  std::int64_t createJob(const std::string& kind, const std::string& params_json);
  void updateJob(std::int64_t id, const std::string& state, double progress,
                 const std::string& message, const std::string& error = {},
                 const std::string& result_json = {});
  JobRecord job(std::int64_t id);
  std::vector<JobRecord> jobs();

  // Models (3D-MiniNet files registered with their metadata)
  std::int64_t registerModel(const std::string& path, const std::string& variant,
                             const std::string& metadata_json);

 private:
  void requireSet(std::int64_t set);
  /// Inside the caller's transaction.
  std::int64_t insertLabelSet(std::int64_t sequence_id, LabelSetKind kind, const std::string& name,
                              const std::string& author, const std::string& params_json,
                              std::optional<std::int64_t> parent,
                              std::optional<std::int64_t> model);
  void writeOwnLabels(std::int64_t set, std::size_t scan, const Labels& labels);
  void applyChanges(std::int64_t set, std::size_t scan, const std::vector<PointChange>& changes,
                    bool forward);
  /// One step of the journal backward (undo) or forward (redo).
  std::optional<EditRecord> step(std::int64_t set, bool forward);

  Database db_;
};

/// A fingerprint of a sequence's content: scan count, stamps and the data of the first and last
/// scans (hex). Changes when the files on disk change.
std::string fingerprint(const Sequence& sequence);

}  // namespace dynalabel::store
