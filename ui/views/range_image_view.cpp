#include "ui/views/range_image_view.hpp"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <cmath>

#include "core/segmentation/point_flags.hpp"
#include "ui/app_settings.hpp"
#include "ui/session/project_session.hpp"
#include "ui/views/cluster_pick.hpp"

namespace dynalabel::ui {

RangeImageView::RangeImageView(ProjectSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setMouseTracking(true);
  setMinimumHeight(120);
  setFocusPolicy(Qt::ClickFocus);
  connect(&session_, &ProjectSession::scanChanged, this, [this] { rebuild(); });
  connect(&session_, &ProjectSession::labelsChanged, this, [this] { rebuild(); });
  connect(&session_, &ProjectSession::filtersChanged, this, [this] { rebuild(); });
  connect(&session_, &ProjectSession::selectionChanged, this, [this] { update(); });
}

void RangeImageView::setColorMode(ColorMode mode) {
  mode_ = mode;
  rebuild();
}

void RangeImageView::rebuild() {
  QElapsedTimer timer;
  timer.start();
  const auto scan_data = session_.scanData();
  if (!scan_data) {
    image_ = QImage();
    update();
    return;
  }
  const RangeImage& im = scan_data->image;
  image_ = QImage(im.cols(), im.rows(), QImage::Format_RGB32);
  image_.fill(QColor(12, 12, 18));
  intensity_scale_ = intensityScale(scan_data->scan);
  const ColorInputs in{&scan_data->scan, &scan_data->world,
                       session_.labels().empty() ? nullptr : &session_.labels(),
                       session_.compareLabels().empty() ? nullptr : &session_.compareLabels(),
                       session_.probabilities().empty() ? nullptr : &session_.probabilities()};
  const auto [z_lo, z_hi] = heightWindow(scan_data->sensor.z());
  for (int r = 0; r < im.rows(); ++r) {
    auto* line = reinterpret_cast<QRgb*>(image_.scanLine(r));
    for (int c = 0; c < im.cols(); ++c) {
      const std::int32_t i = im.index(r, c);
      if (i == RangeImage::kEmpty || !session_.visible(static_cast<std::size_t>(i))) continue;
      const Rgb col =
          colorOfPoint(mode_, in, static_cast<std::size_t>(i), intensity_scale_, z_lo, z_hi);
      line[c] = qRgb(col.r, col.g, col.b);
    }
  }
  last_update_ms_ = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  update();
}

QTransform RangeImageView::transform() const {
  if (image_.isNull()) return {};
  // Fit the width at zoom 1; rows are stretched so the image keeps a readable height.
  const double sx = zoom_ * width() / image_.width();
  const double sy = std::max(1.0, zoom_ * height() / image_.height());
  QTransform t;
  t.translate(pan_.x(), pan_.y());
  t.scale(sx, sy);
  return t;
}

QPointF RangeImageView::toPixel(const QPointF& widget) const {
  return transform().inverted().map(widget);
}

QPointF RangeImageView::widgetPosition(int ring, int column) const {
  return transform().map(QPointF(column + 0.5, ring + 0.5));
}

void RangeImageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(12, 12, 18));
  if (image_.isNull()) {
    p.setPen(Qt::gray);
    p.drawText(rect(), Qt::AlignCenter, tr("No scan loaded"));
    return;
  }
  p.setTransform(transform());
  p.drawImage(QPointF(0, 0), image_);
  // Highlight the selection (yellow) on top.
  const auto scan_data = session_.scanData();
  if (scan_data && !session_.selection().empty()) {
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 230, 0));
    for (std::uint32_t i : session_.selection().points)
      if (i < scan_data->scan.size())
        p.drawRect(QRectF(scan_data->scan.column[i], scan_data->scan.ring[i], 1, 1));
  }
  p.resetTransform();
  p.setPen(QPen(QColor(255, 255, 255, 200), 1, Qt::DashLine));
  p.setBrush(Qt::NoBrush);
  if (tool_ == Tool::Brush && underMouse()) {
    const QTransform t = transform();
    const double rx = brush_radius_ * t.m11(), ry = brush_radius_ * t.m22();
    p.drawEllipse(cursor_, rx, ry);
  }
  if (stroking_ && (tool_ == Tool::Lasso || tool_ == Tool::Rectangle)) {
    const QPolygonF shown = transform().map(stroke_);
    if (tool_ == Tool::Lasso)
      p.drawPolygon(shown);
    else if (shown.size() >= 2)
      p.drawRect(QRectF(shown.first(), shown.last()).normalized());
  }
}

void RangeImageView::wheelEvent(QWheelEvent* e) {
  const double factor = e->angleDelta().y() > 0 ? 1.25 : 0.8;
  const QPointF anchor = e->position();
  const double old = zoom_;
  zoom_ = std::clamp(zoom_ * factor, 1.0, 32.0);
  // Keep the point under the cursor fixed.
  pan_ = anchor - (anchor - pan_) * (zoom_ / old);
  if (zoom_ == 1.0) pan_ = {0.0, 0.0};
  update();
}

std::vector<std::uint32_t> RangeImageView::pointsUnderBrush(const QPointF& px) const {
  std::vector<std::uint32_t> out;
  const auto scan_data = session_.scanData();
  if (!scan_data) return out;
  const RangeImage& im = scan_data->image;
  const int r0 = static_cast<int>(std::floor(px.y())), c0 = static_cast<int>(std::floor(px.x()));
  for (int dr = -brush_radius_; dr <= brush_radius_; ++dr)
    for (int dc = -brush_radius_; dc <= brush_radius_; ++dc) {
      if (dr * dr + dc * dc > brush_radius_ * brush_radius_) continue;
      const int r = r0 + dr;
      if (r < 0 || r >= im.rows()) continue;
      const std::int32_t i = im.index(r, im.wrapColumn(c0 + dc));
      if (i != RangeImage::kEmpty && session_.visible(static_cast<std::size_t>(i)))
        out.push_back(static_cast<std::uint32_t>(i));
    }
  return out;
}

std::vector<std::uint32_t> RangeImageView::pointsInPolygon(const QPolygonF& poly) const {
  std::vector<std::uint32_t> out;
  const auto scan_data = session_.scanData();
  if (!scan_data || poly.size() < 3) return out;
  const RangeImage& im = scan_data->image;
  const QRectF box = poly.boundingRect();
  QPainterPath path;
  path.addPolygon(poly);
  for (int r = std::max(0, static_cast<int>(box.top()));
       r <= std::min(im.rows() - 1, static_cast<int>(box.bottom())); ++r)
    for (int c = std::max(0, static_cast<int>(box.left()));
         c <= std::min(im.cols() - 1, static_cast<int>(box.right())); ++c) {
      const std::int32_t i = im.index(r, c);
      if (i == RangeImage::kEmpty || !session_.visible(static_cast<std::size_t>(i))) continue;
      if (path.contains(QPointF(c + 0.5, r + 0.5))) out.push_back(static_cast<std::uint32_t>(i));
    }
  return out;
}

void RangeImageView::mousePressEvent(QMouseEvent* e) {
  drag_start_ = e->pos();
  if (e->button() == Qt::RightButton || e->button() == Qt::MiddleButton ||
      tool_ == Tool::Navigate) {
    panning_ = true;
    return;
  }
  if (e->button() != Qt::LeftButton || !session_.scanData()) return;
  const QPointF px = toPixel(e->position());
  if (tool_ == Tool::ClusterPick) {
    const auto scan_data = session_.scanData();
    const int r = static_cast<int>(px.y()), c = static_cast<int>(px.x());
    if (r >= 0 && r < scan_data->image.rows() && c >= 0 && c < scan_data->image.cols() &&
        !scan_data->image.empty(r, c)) {
      Selection s;
      s.add(pickCluster(*scan_data, session_.flags(),
                        static_cast<std::uint32_t>(scan_data->image.index(r, c)),
                        AppSettings::labelerConfig()));
      session_.setSelection(s);
      session_.applyLabel(s.points, session_.targetLabel(), tr("cluster pick"));
    }
    return;
  }
  stroking_ = true;
  stroke_.clear();
  stroke_ << px;
  if (tool_ == Tool::Brush) {
    Selection s;
    s.add(pointsUnderBrush(px));
    session_.setSelection(s);
  }
}

void RangeImageView::mouseMoveEvent(QMouseEvent* e) {
  cursor_ = e->position();
  if (panning_) {
    pan_ += QPointF(e->pos() - drag_start_);
    drag_start_ = e->pos();
    update();
    return;
  }
  const QPointF px = toPixel(e->position());
  if (stroking_) {
    if (tool_ == Tool::Brush) {
      Selection s = session_.selection();
      s.add(pointsUnderBrush(px));
      session_.setSelection(s);
    } else if (tool_ == Tool::Lasso) {
      stroke_ << px;
    } else if (tool_ == Tool::Rectangle) {
      if (stroke_.size() > 1) stroke_.removeLast();
      stroke_ << px;
    }
    update();
    return;
  }
  // Hover: what is under the cursor.
  const auto scan_data = session_.scanData();
  if (!scan_data) return;
  const int r = static_cast<int>(std::floor(px.y())), c = static_cast<int>(std::floor(px.x()));
  if (r < 0 || r >= scan_data->image.rows() || c < 0 || c >= scan_data->image.cols() ||
      scan_data->image.empty(r, c)) {
    emit hovered(QString());
  } else {
    const auto i = static_cast<std::size_t>(scan_data->image.index(r, c));
    const Label l = i < session_.labels().size() ? session_.labels()[i] : 0;
    QString state;
    if (i < session_.flags().size()) {
      const auto f = session_.flags()[i];
      if (f & segmentation::flag::kGround)
        state = tr("ground");
      else if (f & segmentation::flag::kCeiling)
        state = tr("ceiling");
      else if (f & segmentation::flag::kCandidate)
        state = tr("candidate");
      else
        state = tr("not a candidate");
    } else if (i < session_.probabilities().size()) {
      state = tr("moving probability %1").arg(session_.probabilities()[i] / 255.0, 0, 'f', 2);
    }
    emit hovered(tr("ring %1, column %2 · range %3 m · %4 · instance %5%6")
                     .arg(r)
                     .arg(c)
                     .arg(static_cast<double>(scan_data->scan.range(i)), 0, 'f', 2)
                     .arg(className(label::classOf(l)))
                     .arg(label::instanceOf(l))
                     .arg(state.isEmpty() ? QString() : tr(" · %1").arg(state)));
  }
  update();
}

void RangeImageView::mouseReleaseEvent(QMouseEvent* e) {
  if (panning_) {
    panning_ = false;
    return;
  }
  if (!stroking_ || e->button() != Qt::LeftButton) return;
  stroking_ = false;
  if (tool_ == Tool::Brush) {
    finishStroke(tr("brush"));
  } else if (tool_ == Tool::Lasso || tool_ == Tool::Rectangle) {
    QPolygonF poly = stroke_;
    if (tool_ == Tool::Rectangle && stroke_.size() >= 2)
      poly = QPolygonF(QRectF(stroke_.first(), stroke_.last()).normalized());
    Selection s;
    s.add(pointsInPolygon(poly));
    session_.setSelection(s);
    finishStroke(tool_ == Tool::Lasso ? tr("lasso") : tr("rectangle"));
  }
  update();
}

void RangeImageView::finishStroke(const QString& description) {
  const auto points = session_.selection().points;
  if (!points.empty()) session_.applyLabel(points, session_.targetLabel(), description);
}

void RangeImageView::leaveEvent(QEvent*) {
  emit hovered(QString());
  update();
}

}  // namespace dynalabel::ui
