#pragma once
// What the GUI is looking at: the open project, the chosen sequence and label sets, the shown
// scan and its labels, the tool's target class, and the undo stack over the edit journal.
// Views and panels read from it and react to its signals; every change goes through it.
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <QObject>
#include <QUndoStack>

#include "core/pipeline/evaluate_sets.hpp"
#include "core/store/project.hpp"
#include "ui/session/scan_cache.hpp"
#include "ui/session/selection.hpp"

namespace dynalabel::ui {

/// What is shown of one scan: the shown set's labels, the compared set's, and the labeller's
/// diagnostics or a model's probabilities (empty where there are none).
struct ScanLabels {
  Labels labels, compare;
  std::vector<std::uint8_t> flags, probabilities;
};

class ProjectSession : public QObject {
  Q_OBJECT
 public:
  explicit ProjectSession(QObject* parent = nullptr);
  ~ProjectSession() override;

  /// Opens or creates a project; throws dynalabel::Error with the reason.
  void openProject(const QString& path, bool create);
  void closeProject();
  bool hasProject() const { return project_ != nullptr; }
  store::Project& project() { return *project_; }
  QString projectPath() const;

  /// Registers a sequence (optionally importing its labels as ground truth) and selects it.
  std::int64_t addSequence(const QString& path, const QString& location, bool import_labels);
  void selectSequence(std::int64_t id);
  std::int64_t sequenceId() const { return sequence_id_; }
  bool hasSequence() const { return cache_ != nullptr; }
  std::size_t scanCount() const;
  const Sequence* sequence() const;
  ScanCache* cache() { return cache_.get(); }

  std::int64_t shownSet() const { return shown_set_; }
  std::optional<std::int64_t> compareSet() const { return compare_set_; }
  void setShownSet(std::int64_t id);
  void setCompareSet(std::optional<std::int64_t> id);
  /// Re-reads the label sets (a job added one).
  void refreshSets();

  std::size_t currentScan() const { return current_scan_; }
  void setScan(std::size_t index);
  std::shared_ptr<const ScanData> scanData() const { return scan_; }
  const Labels& labels() const { return labels_; }
  const Labels& compareLabels() const { return compare_labels_; }
  /// The labeler's per-point diagnostics (candidate, ground, ...) of the set the shown labels
  /// descend from; empty for model sets.
  const std::vector<std::uint8_t>& flags() const { return flags_; }
  /// A model set's moving probabilities (x 255) when the shown labels descend from one.
  const std::vector<std::uint8_t>& probabilities() const { return probabilities_; }
  /// The same for any scan of the sequence (the aggregated view), which has `points` points.
  ScanLabels labelsOfScan(std::size_t scan, std::size_t points) const;

  // Editing
  Label targetLabel() const { return target_label_; }
  void setTargetLabel(Label l);
  /// Labels `points` of the current scan with `label` as one journalled edit (undoable).
  void applyLabel(const std::vector<std::uint32_t>& points, Label label,
                  const QString& description);
  QUndoStack* undoStack() { return &undo_stack_; }
  /// The manual set edits go to (created on the first edit when the shown set is not manual).
  std::optional<std::int64_t> editSet() const { return edit_set_; }
  /// Edits several scans as one undo step (along a track, in the aggregated view).
  void applyEdits(std::vector<store::ScanEdit> edits, const QString& text);
  /// The points the newest edit of this session gave a label in `scan` (empty: none).
  std::vector<std::uint32_t> lastEditedPoints(std::size_t scan) const;
  /// Called by edit commands after the journal changed labels of `scans` in `set`: the set's
  /// stored metrics are recounted for them, and one of them is shown.
  void labelsEdited(std::int64_t set, const std::vector<std::size_t>& scans);

  // Highlighting and filters
  const Selection& selection() const { return selection_; }
  void setSelection(Selection s);
  const std::set<std::uint16_t>& hiddenClasses() const { return hidden_classes_; }
  void setClassHidden(std::uint16_t cls, bool hidden);
  std::pair<float, float> heightFilter() const { return height_filter_; }
  void setHeightFilter(float lo, float hi);
  /// False for points the filters hide.
  bool visible(std::size_t i) const;

 signals:
  void projectChanged();
  void sequenceChanged();
  void setsChanged();
  void scanChanged(std::size_t index);
  void labelsChanged();
  /// The stored metrics of `set` changed (an edit was recounted).
  void metricsChanged(std::int64_t set);
  /// An edit step, its undo or redo changed the labels of these scans.
  void scansEdited(const std::vector<std::size_t>& scans);
  void selectionChanged();
  void filtersChanged();
  void targetLabelChanged();
  void errorOccurred(const QString& message);
  /// Something about the shown scan the user should know (not an error: the scan is shown).
  void scanWarning(const QString& message);

 private:
  void loadLabels();
  void rebuildUndoStack();
  std::int64_t ensureEditSet();
  /// Keeps where the user is (sequence, scan, comparison) for the next opening.
  void rememberView();

  std::unique_ptr<store::Project> project_;
  std::shared_ptr<const Sequence> sequence_;
  std::unique_ptr<ScanCache> cache_;
  std::int64_t sequence_id_ = 0;
  std::int64_t shown_set_ = 0;
  std::optional<std::int64_t> compare_set_;
  std::optional<std::int64_t> edit_set_;
  std::size_t current_scan_ = 0;
  std::shared_ptr<const ScanData> scan_;
  Labels labels_, compare_labels_;
  std::vector<std::uint8_t> flags_;
  std::vector<std::uint8_t> probabilities_;
  Label target_label_ = label::make(label::kMoving);
  QUndoStack undo_stack_;
  pipeline::MetricsRefresher metrics_refresher_;
  std::map<std::size_t, std::vector<std::uint32_t>> last_edit_;
  Selection selection_;
  std::set<std::uint16_t> hidden_classes_;
  std::pair<float, float> height_filter_{-1e9f, 1e9f};
  bool restoring_ = false;
};

}  // namespace dynalabel::ui
