#include "ui/panels/timeline_widget.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "ui/session/project_session.hpp"

namespace dynalabel::ui {

ScoreStrip::ScoreStrip(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(22);
  setToolTip(tr("IoU per scan (red: low, green: high) and review status; click to jump"));
}

void ScoreStrip::setCount(std::size_t n) {
  count_ = n;
  scores_.assign(n, std::nan(""));
  update();
}
void ScoreStrip::setScores(std::vector<double> iou) {
  scores_ = std::move(iou);
  scores_.resize(count_, std::nan(""));
  update();
}
void ScoreStrip::setReviews(std::map<std::size_t, store::ReviewStatus> reviews) {
  reviews_ = std::move(reviews);
  update();
}
void ScoreStrip::setCurrent(std::size_t scan) {
  current_ = scan;
  update();
}

void ScoreStrip::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(30, 30, 36));
  if (count_ == 0) return;
  const double w = static_cast<double>(width()) / static_cast<double>(count_);
  const int top = height() / 3;
  for (std::size_t i = 0; i < count_; ++i) {
    const QRectF cell(std::floor(i * w), top, std::ceil(w) + 1.0,
                      height() - top);  // no seams between cells
    const double s = i < scores_.size() ? scores_[i] : std::nan("");
    if (!std::isnan(s))
      p.fillRect(cell, QColor::fromHsvF(std::clamp(s, 0.0, 1.0) / 3.0, 0.85, 0.85));
    const auto r = reviews_.find(i);
    if (r != reviews_.end()) {
      QColor c = r->second == store::ReviewStatus::Accepted   ? QColor(60, 200, 90)
                 : r->second == store::ReviewStatus::Rejected ? QColor(230, 60, 60)
                 : r->second == store::ReviewStatus::InReview ? QColor(240, 200, 40)
                                                              : QColor(90, 90, 100);
      p.fillRect(QRectF(std::floor(i * w), 0, std::ceil(w) + 1.0, top - 1), c);
    }
  }
  p.setPen(QPen(Qt::white, 2));
  const double x = (static_cast<double>(current_) + 0.5) * w;
  p.drawLine(QPointF(x, 0), QPointF(x, height()));
}

void ScoreStrip::mousePressEvent(QMouseEvent* e) {
  if (count_ == 0) return;
  const auto scan =
      static_cast<std::size_t>(std::clamp(e->position().x() / width(), 0.0, 0.9999) * count_);
  emit scanClicked(scan);
}

TimelineWidget::TimelineWidget(ProjectSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  auto* row = new QHBoxLayout;
  auto button = [&](QStyle::StandardPixmap icon, const QString& tip, int delta) {
    auto* b = new QToolButton(this);
    b->setIcon(style()->standardIcon(icon));
    b->setToolTip(tip);
    connect(b, &QToolButton::clicked, this, [this, delta] { step(delta); });
    row->addWidget(b);
  };
  button(QStyle::SP_MediaSkipBackward, tr("First scan (Home)"), -1000000);
  button(QStyle::SP_MediaSeekBackward, tr("Previous scan (Left)"), -1);
  play_ = new QToolButton(this);
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Play / pause at 10 Hz (Space)"));
  connect(play_, &QToolButton::clicked, this, &TimelineWidget::togglePlay);
  row->addWidget(play_);
  button(QStyle::SP_MediaSeekForward, tr("Next scan (Right)"), 1);
  button(QStyle::SP_MediaSkipForward, tr("Last scan (End)"), 1000000);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("scanSlider");
  row->addWidget(slider_, 1);
  label_ = new QLabel(this);
  label_->setObjectName("scanNumber");
  label_->setMinimumWidth(110);
  row->addWidget(label_);
  layout->addLayout(row);
  strip_ = new ScoreStrip(this);
  layout->addWidget(strip_);

  timer_.setInterval(100);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (session_.currentScan() + 1 >= session_.scanCount())
      togglePlay();
    else
      step(1);
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (static_cast<std::size_t>(v) != session_.currentScan())
      session_.setScan(static_cast<std::size_t>(v));
  });
  connect(strip_, &ScoreStrip::scanClicked, this, [this](std::size_t s) { session_.setScan(s); });
  connect(&session_, &ProjectSession::sequenceChanged, this, [this] {
    strip_->setCount(session_.scanCount());
    refreshReviews();
    syncFromSession();
  });
  connect(&session_, &ProjectSession::scanChanged, this, [this] { syncFromSession(); });
  syncFromSession();
}

void TimelineWidget::syncFromSession() {
  const auto n = session_.scanCount();
  slider_->blockSignals(true);
  slider_->setRange(0, n > 0 ? static_cast<int>(n) - 1 : 0);
  slider_->setValue(static_cast<int>(session_.currentScan()));
  slider_->blockSignals(false);
  // The scan's number is the one in its file name (000002.bin is scan 2), everywhere.
  label_->setText(n ? tr("scan %1 of 0–%2").arg(session_.currentScan()).arg(n - 1)
                    : tr("no sequence"));
  strip_->setCurrent(session_.currentScan());
}

void TimelineWidget::refreshReviews() {
  std::map<std::size_t, store::ReviewStatus> reviews;
  if (session_.hasProject() && session_.hasSequence())
    for (const auto& r : session_.project().reviews(session_.sequenceId()))
      reviews[r.scan] = r.status;
  strip_->setReviews(std::move(reviews));
}

void TimelineWidget::togglePlay() {
  if (timer_.isActive())
    timer_.stop();
  else
    timer_.start();
  play_->setIcon(
      style()->standardIcon(timer_.isActive() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void TimelineWidget::step(int delta) {
  const auto n = static_cast<long>(session_.scanCount());
  if (n == 0) return;
  const long next = std::clamp(static_cast<long>(session_.currentScan()) + delta, 0L, n - 1);
  session_.setScan(static_cast<std::size_t>(next));
}

}  // namespace dynalabel::ui
