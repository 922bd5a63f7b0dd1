#include "ui/panels/track_dock.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <map>

#include "core/pipeline/track_edit.hpp"
#include "ui/class_names.hpp"
#include "ui/session/project_session.hpp"

namespace dynalabel::ui {
namespace {

enum Column { kTrack, kPoints, kHere, kMoving, kFlips, kScans };

/// How often a track's state changes between moving and static over its steps: a flipping
/// track is one the labeller was unsure about.
int flips(const tracking::Track& t) {
  int n = 0;
  for (std::size_t k = 1; k < t.steps.size(); ++k) n += t.steps[k].moving != t.steps[k - 1].moving;
  return n;
}

}  // namespace

TrackDock::TrackDock(ProjectSession& session, QWidget* parent)
    : QDockWidget(tr("Tracks"), parent), session_(session) {
  setObjectName("trackDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  table_ = new QTableWidget(0, 6, body);
  table_->setObjectName("trackTable");
  table_->setHorizontalHeaderLabels({tr("Track"), tr("Points here"), tr("Here"), tr("Moving in"),
                                     tr("State changes"), tr("Scans")});
  table_->horizontalHeaderItem(kFlips)->setToolTip(
      tr("How often the labeller's moving/static call changes along the track: worth a look"));
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(table_, 1);
  summary_ = new QLabel(body);
  summary_->setObjectName("trackEditSummary");
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  auto* buttons = new QHBoxLayout;
  preview_button_ = new QPushButton(tr("Preview along the track"), body);
  preview_button_->setToolTip(
      tr("The target class for the selected object in every scan the labeller followed it in"));
  apply_button_ = new QPushButton(tr("Apply"), body);
  apply_button_->setEnabled(false);
  buttons->addWidget(preview_button_);
  buttons->addWidget(apply_button_);
  layout->addLayout(buttons);
  setWidget(body);

  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) { selectRow(row); });
  connect(preview_button_, &QPushButton::clicked, this, [this] { preview(); });
  connect(apply_button_, &QPushButton::clicked, this, [this] { apply(); });
  // Set ids belong to a project: forget its tracks before showing the next one's.
  connect(&session_, &ProjectSession::projectChanged, this, [this] { tracks_.clear(); });
  connect(&session_, &ProjectSession::scanChanged, this, [this] { refresh(); });
  for (auto signal : {&ProjectSession::setsChanged, &ProjectSession::projectChanged})
    connect(&session_, signal, this, [this] { refresh(); });
  connect(&session_, &ProjectSession::targetLabelChanged, this, [this] { clearPreview(); });
  connect(&session_, &ProjectSession::scansEdited, this, [this] { clearPreview(); });
}

const std::vector<tracking::Track>& TrackDock::tracksOf(std::int64_t set) {
  auto found = tracks_.find(set);
  if (found == tracks_.end())
    found = tracks_.emplace(set, pipeline::loadTracks(session_.project(), set)).first;
  return found->second;
}

void TrackDock::refresh() {
  clearPreview();
  table_->setRowCount(0);
  source_.reset();
  if (!session_.hasProject() || !session_.hasSequence()) return;
  const std::int64_t shown = session_.editSet() ? *session_.editSet() : session_.shownSet();
  if (shown <= 0) return;
  try {
    source_ = pipeline::trackSource(session_.project(), shown);
    if (!source_) {
      summary_->setText(tr("The shown set has no tracks (run the labeller with tracks on)."));
      return;
    }
    const std::size_t scan = session_.currentScan();
    const auto ids = session_.project().loadTrackPoints(*source_, scan);
    if (!ids) return;
    std::map<std::int32_t, std::size_t> here;
    for (const std::int32_t id : *ids)
      if (id >= 0) ++here[id];
    const auto& tracks = tracksOf(*source_);
    for (const auto& [id, points] : here) {
      if (id < 0 || static_cast<std::size_t>(id) >= tracks.size()) continue;
      const tracking::Track& t = tracks[static_cast<std::size_t>(id)];
      if (t.steps.empty()) continue;
      bool moving_here = false;
      int moving_scans = 0;
      for (const auto& s : t.steps) {
        moving_scans += s.moving ? 1 : 0;
        if (s.scan == scan) moving_here = s.moving;
      }
      const int row = table_->rowCount();
      table_->insertRow(row);
      auto* track = new QTableWidgetItem(QString::number(id));
      track->setData(Qt::UserRole, id);
      table_->setItem(row, kTrack, track);
      table_->setItem(row, kPoints, new QTableWidgetItem(QString::number(points)));
      table_->setItem(row, kHere, new QTableWidgetItem(moving_here ? tr("moving") : tr("static")));
      table_->setItem(
          row, kMoving,
          new QTableWidgetItem(tr("%1 of %2 scans").arg(moving_scans).arg(t.steps.size())));
      table_->setItem(row, kFlips, new QTableWidgetItem(QString::number(flips(t))));
      table_->setItem(
          row, kScans,
          new QTableWidgetItem(tr("%1–%2").arg(t.steps.front().scan).arg(t.steps.back().scan)));
    }
    summary_->setText(tr("%n track(s) in scan %1", "", table_->rowCount()).arg(scan));
  } catch (const std::exception& e) {
    summary_->setText(QString::fromUtf8(e.what()));
  }
}

int TrackDock::rows() const {
  return table_->rowCount();
}

QString TrackDock::cell(int row, int column) const {
  const auto* item = table_->item(row, column);
  return item ? item->text() : QString();
}

void TrackDock::selectRow(int row) {
  if (row < 0 || row >= table_->rowCount() || !source_) return;
  const auto id = table_->item(row, kTrack)->data(Qt::UserRole).toInt();
  const auto ids = session_.project().loadTrackPoints(*source_, session_.currentScan());
  if (!ids) return;
  std::vector<std::uint32_t> points;
  for (std::size_t i = 0; i < ids->size(); ++i)
    if ((*ids)[i] == id) points.push_back(static_cast<std::uint32_t>(i));
  Selection s;
  s.add(points);
  session_.setSelection(s);
}

bool TrackDock::preview() {
  clearPreview();
  if (!source_) return false;
  const std::size_t scan = session_.currentScan();
  std::vector<std::uint32_t> points = session_.selection().points;
  if (points.empty()) points = session_.lastEditedPoints(scan);
  const auto track = pipeline::trackOfPoints(session_.project(), *source_, scan, points);
  if (!track) {
    summary_->setText(tr("Select an object on a track first (click a row, or paint it)."));
    return false;
  }
  const auto& tracks = tracksOf(*source_);
  if (*track >= tracks.size()) return false;
  std::vector<std::size_t> scans;
  for (const auto& s : tracks[*track].steps) scans.push_back(s.scan);
  const std::int64_t labels = session_.editSet() ? *session_.editSet() : session_.shownSet();
  pending_ = pipeline::editAlongTrack(session_.project(), *source_, labels, *track, scans,
                                      session_.targetLabel());
  pending_track_ = track;
  std::size_t changed = 0;
  for (const auto& e : pending_) changed += e.indices.size();
  if (pending_.empty()) {
    summary_->setText(tr("Track %1 is %2 in every scan already.")
                          .arg(*track)
                          .arg(className(label::classOf(session_.targetLabel()))));
    return true;
  }
  summary_->setText(tr("Track %1: %2 points to %3 in %4 scans (%5–%6). Apply to change them.")
                        .arg(*track)
                        .arg(changed)
                        .arg(className(label::classOf(session_.targetLabel())))
                        .arg(pending_.size())
                        .arg(pending_.front().scan)
                        .arg(pending_.back().scan));
  // The shown scan's share of the change is highlighted.
  Selection s;
  for (const auto& e : pending_)
    if (e.scan == scan) s.add(e.indices);
  session_.setSelection(s);
  apply_button_->setEnabled(true);
  return true;
}

void TrackDock::apply() {
  if (pending_.empty() || !pending_track_) return;
  std::size_t changed = 0;
  for (const auto& e : pending_) changed += e.indices.size();
  const QString text = tr("track %1: %2 points to %3 in %4 scans")
                           .arg(*pending_track_)
                           .arg(changed)
                           .arg(className(label::classOf(session_.targetLabel())))
                           .arg(pending_.size());
  auto edits = std::move(pending_);
  clearPreview();
  session_.applyEdits(std::move(edits), text);
}

void TrackDock::clearPreview() {
  pending_.clear();
  pending_track_.reset();
  if (apply_button_) apply_button_->setEnabled(false);
}

}  // namespace dynalabel::ui
