#include "ui/session/project_session.hpp"

#include <algorithm>

#include <QCoreApplication>
#include <QFileInfo>

#include "core/common/error.hpp"
#include "core/pipeline/import_sequence.hpp"
#include "ui/app_settings.hpp"
#include "ui/class_names.hpp"
#include "ui/session/edit_command.hpp"

namespace dynalabel::ui {

ProjectSession::ProjectSession(QObject* parent) : QObject(parent) {
  setProperty("author", AppSettings::author());
}

ProjectSession::~ProjectSession() = default;

void ProjectSession::openProject(const QString& path, bool create) {
  auto project = std::make_unique<store::Project>(
      path.toStdString(), create ? store::Project::Mode::CreateOrOpen : store::Project::Mode::Open);
  closeProject();
  project_ = std::move(project);
  AppSettings::addRecentProject(QFileInfo(path).absoluteFilePath());
  emit projectChanged();
  // Back where the user left it: the sequence, the scan, the set compared with.
  const ProjectView left = AppSettings::projectView(projectPath());
  const auto sequences = project_->sequences();
  if (sequences.empty()) return;
  std::int64_t sequence = sequences.front().id;
  for (const auto& s : sequences)
    if (s.id == left.sequence) sequence = s.id;
  restoring_ = true;
  selectSequence(sequence);
  if (sequence == left.sequence) {
    for (const auto& set : project_->labelSets(sequence))
      if (set.id == left.compare_set) setCompareSet(set.id);
    setScan(std::min(left.scan, scanCount() ? scanCount() - 1 : 0));
  }
  restoring_ = false;
  rememberView();
}

void ProjectSession::rememberView() {
  if (!project_ || restoring_) return;
  AppSettings::setProjectView(projectPath(),
                              {sequence_id_, current_scan_, compare_set_ ? *compare_set_ : 0});
}

void ProjectSession::closeProject() {
  undo_stack_.clear();
  last_edit_.clear();
  metrics_refresher_ = {};
  cache_.reset();
  sequence_.reset();
  project_.reset();
  scan_.reset();
  labels_.clear();
  compare_labels_.clear();
  flags_.clear();
  sequence_id_ = shown_set_ = 0;
  compare_set_.reset();
  edit_set_.reset();
  current_scan_ = 0;
  selection_ = {};
  emit projectChanged();
}

QString ProjectSession::projectPath() const {
  return project_ ? QString::fromStdString(project_->path()) : QString();
}

std::int64_t ProjectSession::addSequence(const QString& path, const QString& location,
                                         bool import_labels) {
  const auto sequence = openSequence(path.toStdString());
  // Its own labels become the ground truth when the project knows nothing of it yet.
  const auto known = project_->findSequence(sequence->info().path);
  std::optional<pipeline::ImportedLabels> labels;
  if (import_labels && sequence->info().labelled_scans > 0 &&
      (!known || project_->labelSets(known->id).empty())) {
    labels.emplace();
    labels->name = "ground truth";
  }
  const std::int64_t id =
      pipeline::importSequence(*project_, *sequence, location.toStdString(), labels).sequence_id;
  selectSequence(id);
  return id;
}

void ProjectSession::selectSequence(std::int64_t id) {
  const auto record = project_->sequence(id);
  sequence_ = openSequence(record.path);
  cache_ = std::make_unique<ScanCache>(sequence_);
  sequence_id_ = id;
  current_scan_ = 0;
  shown_set_ = 0;
  compare_set_.reset();
  edit_set_.reset();
  // Show the newest editable work: a manual set, else an automatic one, else anything.
  const auto sets = project_->labelSets(id);
  for (const auto& s : sets)
    if (s.kind == store::LabelSetKind::Auto || s.kind == store::LabelSetKind::Model)
      shown_set_ = s.id;
  for (const auto& s : sets)
    if (s.kind == store::LabelSetKind::Manual) shown_set_ = s.id;
  if (shown_set_ == 0 && !sets.empty()) shown_set_ = sets.front().id;
  rebuildUndoStack();
  emit sequenceChanged();
  emit setsChanged();
  setScan(0);
}

std::size_t ProjectSession::scanCount() const {
  return sequence_ ? sequence_->size() : 0;
}
const Sequence* ProjectSession::sequence() const {
  return sequence_.get();
}

void ProjectSession::setShownSet(std::int64_t id) {
  if (id == shown_set_) return;
  shown_set_ = id;
  edit_set_.reset();
  rebuildUndoStack();
  loadLabels();
  emit setsChanged();
  emit labelsChanged();
}

void ProjectSession::setCompareSet(std::optional<std::int64_t> id) {
  compare_set_ = id;
  rememberView();
  loadLabels();
  emit setsChanged();
  emit labelsChanged();
}

void ProjectSession::refreshSets() {
  emit setsChanged();
}

void ProjectSession::setScan(std::size_t index) {
  if (!cache_ || index >= scanCount()) return;
  try {
    scan_ = cache_->get(index);
  } catch (const std::exception& e) {
    emit errorOccurred(QString::fromUtf8(e.what()));
    return;
  }
  current_scan_ = index;
  rememberView();
  selection_ = {};
  loadLabels();
  cache_->prefetch(index);
  emit scanChanged(index);
  if (!scan_->deskew_problem.empty())
    emit scanWarning(tr("Scan %1 is shown as recorded, not deskewed: %2")
                         .arg(index)
                         .arg(QString::fromStdString(scan_->deskew_problem)));
  emit labelsChanged();
}

ScanLabels ProjectSession::labelsOfScan(std::size_t scan, std::size_t points) const {
  ScanLabels out;
  if (!project_) return out;
  auto fetch = [&](std::int64_t set) {
    auto l = project_->loadLabels(set, scan);
    return (l && l->size() == points) ? *l : Labels();
  };
  const std::int64_t shown = edit_set_ ? *edit_set_ : shown_set_;
  if (shown) out.labels = fetch(shown);
  if (compare_set_) out.compare = fetch(*compare_set_);
  // Diagnostics (or a model's probabilities) come from the set the shown labels descend from.
  for (std::optional<std::int64_t> s = shown ? std::optional<std::int64_t>(shown) : std::nullopt;
       s;) {
    const auto record = project_->labelSet(*s);
    if (auto f = project_->loadFlags(*s, scan)) {
      if (f->size() == points)
        (record.kind == store::LabelSetKind::Model ? out.probabilities : out.flags) = std::move(*f);
      break;
    }
    s = record.parent_id;
  }
  return out;
}

void ProjectSession::loadLabels() {
  ScanLabels loaded;
  if (scan_) loaded = labelsOfScan(current_scan_, scan_->scan.size());
  labels_ = std::move(loaded.labels);
  compare_labels_ = std::move(loaded.compare);
  flags_ = std::move(loaded.flags);
  probabilities_ = std::move(loaded.probabilities);
}

void ProjectSession::setTargetLabel(Label l) {
  target_label_ = l;
  emit targetLabelChanged();
}

std::int64_t ProjectSession::ensureEditSet() {
  if (edit_set_) return *edit_set_;
  if (shown_set_ == 0) fail("choose a label set to edit (or run the labeler) first");
  const auto shown = project_->labelSet(shown_set_);
  if (shown.kind == store::LabelSetKind::Manual) {
    edit_set_ = shown_set_;
  } else {
    edit_set_ = project_->createManualSet(shown_set_, property("author").toString().toStdString());
    shown_set_ = *edit_set_;
    emit setsChanged();
  }
  return *edit_set_;
}

void ProjectSession::applyLabel(const std::vector<std::uint32_t>& points, Label label,
                                const QString& description) {
  if (!project_ || !scan_ || points.empty()) return;
  // The history says what the stroke did, not only which tool made it.
  const QString text = tr("%1: %n point(s) to %2 in scan %3", "", static_cast<int>(points.size()))
                           .arg(description, className(label::classOf(label)))
                           .arg(current_scan_);
  applyEdits({{current_scan_, points, {label}}}, text);
}

void ProjectSession::applyEdits(std::vector<store::ScanEdit> edits, const QString& text) {
  if (!project_ || edits.empty()) return;
  try {
    const std::int64_t set = ensureEditSet();
    last_edit_.clear();
    for (const auto& e : edits) last_edit_[e.scan] = e.indices;
    undo_stack_.push(new EditCommand(*this, set, std::move(edits), text));
    // The painted points show their new label, not the selection's highlight.
    setSelection({});
  } catch (const std::exception& e) {
    emit errorOccurred(QString::fromUtf8(e.what()));
  }
}

std::vector<std::uint32_t> ProjectSession::lastEditedPoints(std::size_t scan) const {
  const auto found = last_edit_.find(scan);
  return found == last_edit_.end() ? std::vector<std::uint32_t>{} : found->second;
}

void ProjectSession::labelsEdited(std::int64_t set, const std::vector<std::size_t>& scans) {
  try {
    if (!metrics_refresher_.refresh(*project_, *sequence_, set, scans).empty())
      emit metricsChanged(set);
  } catch (const std::exception& e) {
    emit scanWarning(tr("The IoU of the edited scans could not be recounted: %1")
                         .arg(QString::fromUtf8(e.what())));
  }
  emit scansEdited(scans);
  if (scans.empty()) return;
  // Show a scan the step changed (the undone or redone one), the shown one when it is among them.
  if (std::find(scans.begin(), scans.end(), current_scan_) == scans.end()) {
    setScan(scans.front());
    return;
  }
  loadLabels();
  emit labelsChanged();
}

void ProjectSession::rebuildUndoStack() {
  undo_stack_.clear();
  if (!project_ || shown_set_ == 0) return;
  const auto set = project_->labelSet(shown_set_);
  if (set.kind != store::LabelSetKind::Manual) return;
  edit_set_ = shown_set_;
  // One command per step: the edits of a step share its group.
  const auto history = project_->history(shown_set_);
  EditCommand::replaying = true;
  int applied = 0;
  for (std::size_t k = 0; k < history.size();) {
    const auto& first = history[k];
    std::vector<std::size_t> scans;
    for (; k < history.size() && history[k].group_id == first.group_id; ++k)
      scans.push_back(history[k].scan);
    undo_stack_.push(
        new EditCommand(*this, shown_set_, first.group_id, std::move(scans),
                        QString::fromStdString(first.description + " (" + first.author + ")")));
    if (!first.undone) ++applied;
  }
  undo_stack_.setIndex(applied);
  undo_stack_.setClean();
  EditCommand::replaying = false;
}

void ProjectSession::setSelection(Selection s) {
  selection_ = std::move(s);
  emit selectionChanged();
}

void ProjectSession::setClassHidden(std::uint16_t cls, bool hidden) {
  if (hidden)
    hidden_classes_.insert(cls);
  else
    hidden_classes_.erase(cls);
  emit filtersChanged();
}

void ProjectSession::setHeightFilter(float lo, float hi) {
  height_filter_ = {lo, hi};
  emit filtersChanged();
}

bool ProjectSession::visible(std::size_t i) const {
  if (!scan_ || i >= scan_->scan.size()) return false;
  if (!hidden_classes_.empty() && i < labels_.size() &&
      hidden_classes_.count(label::classOf(labels_[i])))
    return false;
  const float z = scan_->world[i].z();
  return z >= height_filter_.first && z <= height_filter_.second;
}

}  // namespace dynalabel::ui
