#include "ui/views/point_cloud_view.hpp"

#include <map>

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QPainterPath>
#include <QWheelEvent>
#include <cmath>
#include <unordered_set>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "core/geometry/voxel_filter.hpp"
#include "ui/app_settings.hpp"
#include "ui/session/project_session.hpp"
#include "ui/views/cluster_pick.hpp"

namespace dynalabel::ui {
namespace {

constexpr std::size_t kLodBudget = 300'000;

/// Points as VTK vertices (one cell of all points: cheap to build and to draw).
void setPoints(vtkPolyData* poly, const std::vector<Eigen::Vector3f>& pts,
               vtkUnsignedCharArray* colors) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), pts[i].x(), pts[i].y(), pts[i].z());
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(pts.size()) + 1);
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(pts.size()));
  for (vtkIdType i = 0; i <= static_cast<vtkIdType>(pts.size()); ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(pts.size()); ++i) connectivity->SetValue(i, i);
  verts->SetData(offsets, connectivity);
  poly->SetPoints(points);
  poly->SetVerts(verts);
  poly->GetPointData()->SetScalars(colors);
}

vtkSmartPointer<vtkUnsignedCharArray> colorArray(std::size_t n) {
  auto c = vtkSmartPointer<vtkUnsignedCharArray>::New();
  c->SetNumberOfComponents(3);
  c->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return c;
}

}  // namespace

PointCloudView::PointCloudView(ProjectSession& session, QWidget* parent)
    : VtkRenderWidget(parent), session_(session), camera_(renderer()->GetActiveCamera()) {
  cloud_ = vtkSmartPointer<vtkPolyData>::New();
  lod_cloud_ = vtkSmartPointer<vtkPolyData>::New();
  colors_ = colorArray(0);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(cloud_);
  mapper->SetColorModeToDirectScalars();
  cloud_actor_ = vtkSmartPointer<vtkActor>::New();
  cloud_actor_->SetMapper(mapper);
  cloud_actor_->GetProperty()->SetPointSize(2);
  cloud_actor_->GetProperty()->SetLighting(false);
  renderer()->AddActor(cloud_actor_);

  trajectory_ = vtkSmartPointer<vtkPolyData>::New();
  auto tmapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  tmapper->SetInputData(trajectory_);
  trajectory_actor_ = vtkSmartPointer<vtkActor>::New();
  trajectory_actor_->SetMapper(tmapper);
  trajectory_actor_->GetProperty()->SetColor(0.2, 0.8, 1.0);
  trajectory_actor_->GetProperty()->SetLineWidth(2);
  trajectory_actor_->GetProperty()->SetLighting(false);
  renderer()->AddActor(trajectory_actor_);

  map_ = vtkSmartPointer<vtkPolyData>::New();
  auto map_mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  map_mapper->SetInputData(map_);
  map_mapper->SetColorModeToDirectScalars();
  map_actor_ = vtkSmartPointer<vtkActor>::New();
  map_actor_->SetMapper(map_mapper);
  map_actor_->GetProperty()->SetPointSize(2);
  map_actor_->GetProperty()->SetLighting(false);
  map_actor_->SetVisibility(false);
  renderer()->AddActor(map_actor_);

  overlay_ = vtkSmartPointer<vtkPolyData>::New();
  auto omapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  omapper->SetInputData(overlay_);
  overlay_actor_ = vtkSmartPointer<vtkActor2D>::New();
  overlay_actor_->SetMapper(omapper);
  overlay_actor_->GetProperty()->SetColor(1.0, 1.0, 1.0);
  renderer()->AddActor2D(overlay_actor_);

  rest_timer_.setSingleShot(true);
  rest_timer_.setInterval(200);
  connect(&rest_timer_, &QTimer::timeout, this, [this] { endInteraction(); });
  connect(&session_, &ProjectSession::scanChanged, this, [this] { rebuild(); });
  connect(&session_, &ProjectSession::sequenceChanged, this, [this] {
    camera_placed_ = false;
    updateTrajectory();
  });
  connect(&session_, &ProjectSession::labelsChanged, this,
          [this] { aggregate_ > 1 ? rebuild() : recolor(); });
  connect(&session_, &ProjectSession::filtersChanged, this, [this] { rebuild(); });
  connect(&session_, &ProjectSession::selectionChanged, this, [this] { recolor(); });
}

PointCloudView::~PointCloudView() = default;

void PointCloudView::setColorMode(ColorMode mode) {
  mode_ = mode;
  if (aggregate_ > 1)
    rebuild();
  else
    recolor();
}

void PointCloudView::setTool(Tool tool) {
  tool_ = tool;
  updateOverlay();
}

void PointCloudView::setPointSize(int size) {
  cloud_actor_->GetProperty()->SetPointSize(static_cast<float>(size));
  render();
}

void PointCloudView::setAggregation(int scans) {
  aggregate_ = std::max(1, scans);
  rebuild();
}

void PointCloudView::setShowTrajectory(bool show) {
  trajectory_actor_->SetVisibility(show);
  render();
}

void PointCloudView::setOdometryMap(const std::vector<Eigen::Vector3f>& map,
                                    const std::vector<Eigen::Vector3f>& discarded) {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  if (session_.cache()) origin = session_.cache()->origin().cast<float>();
  std::vector<Eigen::Vector3f> pts;
  pts.reserve(map.size() + discarded.size());
  for (const auto& p : map) pts.push_back(p - origin);
  for (const auto& p : discarded) pts.push_back(p - origin);
  auto colors = colorArray(pts.size());
  const Rgb map_colour{110, 150, 190}, dynamic_colour{235, 40, 40};
  for (std::size_t i = 0; i < pts.size(); ++i)
    colors->SetTypedTuple(static_cast<vtkIdType>(i),
                          i < map.size() ? &map_colour.r : &dynamic_colour.r);
  setPoints(map_, pts, colors);
  map_->Modified();
  map_points_ = map.size();
  map_discarded_ = discarded.size();
}

void PointCloudView::setShowOdometryMap(bool show) {
  map_actor_->SetVisibility(show && map_points_ + map_discarded_ > 0);
  render();
}

bool PointCloudView::showingOdometryMap() const {
  return map_actor_->GetVisibility() != 0;
}

void PointCloudView::setCameraPreset(CameraPreset preset) {
  preset_ = preset;
  const auto scan_data = session_.scanData();
  if (!scan_data) return;
  const Eigen::Matrix3d r = scan_data->scan.pose.linear();
  camera_.apply(preset, scan_data->sensor.cast<double>(), std::atan2(r(1, 0), r(0, 0)), 20.0);
  camera_placed_ = true;
  render();
}

std::size_t PointCloudView::shownPoints() const {
  auto* mapper = vtkPolyDataMapper::SafeDownCast(cloud_actor_->GetMapper());
  auto* poly = mapper ? vtkPolyData::SafeDownCast(mapper->GetInput()) : nullptr;
  return poly ? static_cast<std::size_t>(poly->GetNumberOfPoints()) : 0;
}

void PointCloudView::rebuild() {
  const auto scan_data = session_.scanData();
  if (!scan_data) return;
  if (aggregate_ > 1) {
    buildAggregate();
  } else {
    // The shown scan, without the points the filters hide.
    std::vector<Eigen::Vector3f> pts;
    vertex_point_.clear();
    point_vertex_.assign(scan_data->scan.size(), -1);
    for (std::size_t i = 0; i < scan_data->scan.size(); ++i) {
      if (!scan_data->scan.hasReturn(i) || !session_.visible(i)) continue;
      point_vertex_[i] = static_cast<std::int32_t>(pts.size());
      vertex_point_.push_back(static_cast<std::uint32_t>(i));
      pts.push_back(scan_data->world[i]);
    }
    colors_ = colorArray(pts.size());
    setPoints(cloud_, pts, colors_);
    vtkPolyDataMapper::SafeDownCast(cloud_actor_->GetMapper())->SetInputData(cloud_);
    recolor();
  }
  if (!camera_placed_) setCameraPreset(preset_);
  updateTrajectory();
  render();
}

void PointCloudView::recolor() {
  const auto scan_data = session_.scanData();
  if (!scan_data || aggregate_ > 1 || vertex_point_.empty()) {
    render();
    return;
  }
  QElapsedTimer timer;
  timer.start();
  const ColorInputs in{&scan_data->scan, &scan_data->world,
                       session_.labels().empty() ? nullptr : &session_.labels(),
                       session_.compareLabels().empty() ? nullptr : &session_.compareLabels(),
                       session_.probabilities().empty() ? nullptr : &session_.probabilities()};
  const float scale = intensityScale(scan_data->scan);
  const auto [z_lo, z_hi] = heightWindow(scan_data->sensor.z());
  auto* out = colors_->GetPointer(0);
  for (std::size_t v = 0; v < vertex_point_.size(); ++v) {
    const Rgb c = colorOfPoint(mode_, in, vertex_point_[v], scale, z_lo, z_hi);
    out[3 * v] = c.r;
    out[3 * v + 1] = c.g;
    out[3 * v + 2] = c.b;
  }
  for (std::uint32_t i : session_.selection().points) {
    if (i >= point_vertex_.size() || point_vertex_[i] < 0) continue;
    const auto v = static_cast<std::size_t>(point_vertex_[i]);
    out[3 * v] = 255;
    out[3 * v + 1] = 230;
    out[3 * v + 2] = 0;
  }
  colors_->Modified();
  last_update_ms_ = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  render();
}

void PointCloudView::buildAggregate() {
  // The last N scans in the world frame, coloured in the chosen mode (the paper's map figures:
  // labels, moving red over static grey); heights on one scale, the shown scan's.
  const std::size_t last = session_.currentScan();
  const auto [z_lo, z_hi] = heightWindow(session_.scanData()->sensor.z());
  const std::size_t first = last + 1 >= static_cast<std::size_t>(aggregate_)
                                ? last + 1 - static_cast<std::size_t>(aggregate_)
                                : 0;
  std::vector<Eigen::Vector3f> pts;
  std::vector<Rgb> cols;
  aggregate_origin_.clear();
  for (std::size_t k = first; k <= last; ++k) {
    std::shared_ptr<const ScanData> d;
    try {
      d = session_.cache()->get(k);
    } catch (const std::exception&) {
      continue;
    }
    // Coloured as the single scan would be, in the chosen mode.
    const ScanLabels shown = session_.labelsOfScan(k, d->scan.size());
    const ColorInputs in{&d->scan, &d->world, shown.labels.empty() ? nullptr : &shown.labels,
                         shown.compare.empty() ? nullptr : &shown.compare,
                         shown.probabilities.empty() ? nullptr : &shown.probabilities};
    const float scale = intensityScale(d->scan);
    for (std::size_t i = 0; i < d->scan.size(); ++i) {
      if (!d->scan.hasReturn(i)) continue;
      pts.push_back(d->world[i]);
      cols.push_back(colorOfPoint(mode_, in, i, scale, z_lo, z_hi));
      aggregate_origin_.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(i));
    }
  }
  vertex_point_.clear();
  point_vertex_.clear();
  colors_ = colorArray(pts.size());
  for (std::size_t i = 0; i < cols.size(); ++i)
    colors_->SetTypedTuple(static_cast<vtkIdType>(i), &cols[i].r);
  setPoints(cloud_, pts, colors_);
  aggregate_world_ = pts;
  // Level of detail: one point per voxel, the voxel grown until the budget holds.
  float voxel = 0.05f;
  std::vector<std::uint32_t> keep;
  do {
    keep = firstPointPerVoxel(pts, voxel);
    voxel *= 1.5f;
  } while (keep.size() > kLodBudget);
  std::vector<Eigen::Vector3f> lod_pts;
  auto lod_colors = colorArray(keep.size());
  for (std::size_t k = 0; k < keep.size(); ++k) {
    lod_pts.push_back(pts[keep[k]]);
    lod_colors->SetTypedTuple(static_cast<vtkIdType>(k), &cols[keep[k]].r);
  }
  setPoints(lod_cloud_, lod_pts, lod_colors);
  vtkPolyDataMapper::SafeDownCast(cloud_actor_->GetMapper())
      ->SetInputData(lod_active_ ? lod_cloud_ : cloud_);
}

void PointCloudView::updateTrajectory() {
  const Sequence* seq = session_.sequence();
  if (!seq || seq->trajectory().empty() || !session_.cache()) return;
  const Eigen::Vector3d origin = session_.cache()->origin();
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const auto poses = posesAtScans(*seq).poses();
  lines->InsertNextCell(static_cast<vtkIdType>(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d p = poses[i].pose.translation() - origin;
    points->InsertNextPoint(p.x(), p.y(), p.z());
    lines->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  trajectory_->SetPoints(points);
  trajectory_->SetLines(lines);
  trajectory_->Modified();
}

void PointCloudView::updateOverlay() {
  // The brush circle or the lasso/rectangle outline, in display coordinates (origin bottom-left).
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const double h = height() * devicePixelRatioF(), s = devicePixelRatioF();
  auto add = [&](const std::vector<QPointF>& poly, bool closed) {
    if (poly.size() < 2) return;
    const vtkIdType first = points->GetNumberOfPoints();
    for (const auto& q : poly) points->InsertNextPoint(q.x() * s, h - q.y() * s, 0.0);
    lines->InsertNextCell(static_cast<vtkIdType>(poly.size() + (closed ? 1 : 0)));
    for (std::size_t k = 0; k < poly.size(); ++k)
      lines->InsertCellPoint(first + static_cast<vtkIdType>(k));
    if (closed) lines->InsertCellPoint(first);
  };
  if (tool_ == Tool::Brush && underMouse()) {
    std::vector<QPointF> circle;
    const QPointF c = mapFromGlobal(QCursor::pos());
    for (int k = 0; k < 32; ++k)
      circle.emplace_back(c.x() + brush_radius_ * std::cos(k * M_PI / 16),
                          c.y() + brush_radius_ * std::sin(k * M_PI / 16));
    add(circle, true);
  }
  if (stroking_ && tool_ == Tool::Lasso)
    add(std::vector<QPointF>(stroke_.begin(), stroke_.end()), true);
  if (stroking_ && tool_ == Tool::Rectangle && stroke_.size() >= 2) {
    const QRectF r = QRectF(stroke_.first(), stroke_.last()).normalized();
    add({r.topLeft(), r.topRight(), r.bottomRight(), r.bottomLeft()}, true);
  }
  overlay_->SetPoints(points);
  overlay_->SetLines(lines);
  overlay_->Modified();
}

void PointCloudView::projectPoints() {
  // World -> widget coordinates for the tools: of every point of the shown scan, or of every
  // vertex of the aggregated cloud.
  const auto scan_data = session_.scanData();
  const bool aggregated = aggregate_ > 1;
  const std::size_t n = aggregated  ? aggregate_world_.size()
                        : scan_data ? scan_data->scan.size()
                                    : 0;
  screen_.assign(n, QPointF(std::nan(""), std::nan("")));
  if (!scan_data) return;
  const double aspect = static_cast<double>(width()) / std::max(1, height());
  vtkMatrix4x4* m =
      renderer()->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  double a[16];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a[r * 4 + c] = m->GetElement(r, c);
  for (std::size_t i = 0; i < n; ++i) {
    if (!aggregated && (!scan_data->scan.hasReturn(i) || !session_.visible(i))) continue;
    const Eigen::Vector3f& p = aggregated ? aggregate_world_[i] : scan_data->world[i];
    const double w = a[12] * p.x() + a[13] * p.y() + a[14] * p.z() + a[15];
    if (w <= 1e-6) continue;
    const double x = (a[0] * p.x() + a[1] * p.y() + a[2] * p.z() + a[3]) / w;
    const double y = (a[4] * p.x() + a[5] * p.y() + a[6] * p.z() + a[7]) / w;
    screen_[i] = QPointF((x + 1.0) * 0.5 * width(), (1.0 - y) * 0.5 * height());
  }
}

QPointF PointCloudView::aggregatedPosition(std::size_t scan, std::size_t point) {
  projectPoints();
  for (std::size_t v = 0; v < aggregate_origin_.size(); ++v)
    if (aggregate_origin_[v].first == scan && aggregate_origin_[v].second == point)
      return v < screen_.size() ? screen_[v] : QPointF();
  return QPointF(std::nan(""), std::nan(""));
}

void PointCloudView::markAggregated(const std::vector<std::uint32_t>& vertices) {
  // The stroke so far, yellow like the single scan's selection.
  auto* out = colors_->GetPointer(0);
  for (const std::uint32_t v : vertices) {
    if (v >= aggregate_origin_.size()) continue;
    if (!stroke_picked_.insert(v).second) continue;
    out[3 * v] = 255;
    out[3 * v + 1] = 230;
    out[3 * v + 2] = 0;
  }
  colors_->Modified();
}

void PointCloudView::applyAggregated(const QString& tool) {
  // Every shown scan the stroke touched, as one undo step.
  std::map<std::size_t, std::vector<std::uint32_t>> by_scan;
  for (const std::uint32_t v : stroke_picked_)
    by_scan[aggregate_origin_[v].first].push_back(aggregate_origin_[v].second);
  stroke_picked_.clear();
  if (by_scan.empty()) return;
  std::vector<store::ScanEdit> edits;
  std::size_t points = 0;
  for (auto& [scan, indices] : by_scan) {
    points += indices.size();
    edits.push_back({scan, std::move(indices), {session_.targetLabel()}});
  }
  const QString text = tr("%1: %2 points to %3 in %4 scans")
                           .arg(tool)
                           .arg(points)
                           .arg(className(label::classOf(session_.targetLabel())))
                           .arg(edits.size());
  session_.applyEdits(std::move(edits), text);
}

QPointF PointCloudView::widgetPosition(std::size_t point) {
  projectPoints();
  return point < screen_.size() ? screen_[point] : QPointF();
}

std::vector<std::uint32_t> PointCloudView::pickBrush(const QPointF& c) const {
  std::vector<std::uint32_t> out;
  const double r2 = static_cast<double>(brush_radius_) * brush_radius_;
  for (std::size_t i = 0; i < screen_.size(); ++i) {
    const QPointF d = screen_[i] - c;
    if (!std::isnan(d.x()) && d.x() * d.x() + d.y() * d.y() <= r2)
      out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

std::vector<std::uint32_t> PointCloudView::pickPolygon(const QPolygonF& poly) const {
  std::vector<std::uint32_t> out;
  if (poly.size() < 3) return out;
  QPainterPath path;
  path.addPolygon(poly);
  const QRectF box = poly.boundingRect();
  for (std::size_t i = 0; i < screen_.size(); ++i)
    if (!std::isnan(screen_[i].x()) && box.contains(screen_[i]) && path.contains(screen_[i]))
      out.push_back(static_cast<std::uint32_t>(i));
  return out;
}

std::int64_t PointCloudView::nearestPoint(const QPointF& c, double max_pixels) const {
  std::int64_t best = -1;
  double best_d = max_pixels * max_pixels;
  for (std::size_t i = 0; i < screen_.size(); ++i) {
    if (std::isnan(screen_[i].x())) continue;
    const QPointF d = screen_[i] - c;
    const double d2 = d.x() * d.x() + d.y() * d.y();
    if (d2 < best_d) {
      best_d = d2;
      best = static_cast<std::int64_t>(i);
    }
  }
  return best;
}

void PointCloudView::beginInteraction() {
  rest_timer_.stop();
  if (aggregate_ > 1 && !lod_active_) {
    lod_active_ = true;
    vtkPolyDataMapper::SafeDownCast(cloud_actor_->GetMapper())->SetInputData(lod_cloud_);
  }
}

void PointCloudView::endInteraction() {
  if (lod_active_) {
    lod_active_ = false;
    vtkPolyDataMapper::SafeDownCast(cloud_actor_->GetMapper())->SetInputData(cloud_);
    render();
  }
}

void PointCloudView::mousePressEvent(QMouseEvent* e) {
  button_ = e->button();
  last_ = e->pos();
  // The cluster pick works on one scan; brush, lasso and rectangle also on aggregated scans.
  const bool edit = tool_ != Tool::Navigate && e->button() == Qt::LeftButton &&
                    session_.scanData() && (aggregate_ == 1 || tool_ != Tool::ClusterPick);
  if (!edit) {
    beginInteraction();
    return;
  }
  projectPoints();
  if (aggregate_ > 1) {
    stroking_ = true;
    stroke_picked_.clear();
    stroke_.clear();
    stroke_ << e->position();
    if (tool_ == Tool::Brush) markAggregated(pickBrush(e->position()));
    render();
    return;
  }
  if (tool_ == Tool::ClusterPick) {
    const std::int64_t seed = nearestPoint(e->position(), 12.0);
    if (seed >= 0) {
      Selection s;
      s.add(pickCluster(*session_.scanData(), session_.flags(), static_cast<std::uint32_t>(seed),
                        AppSettings::labelerConfig()));
      session_.setSelection(s);
      session_.applyLabel(s.points, session_.targetLabel(), tr("cluster pick"));
    }
    return;
  }
  stroking_ = true;
  stroke_.clear();
  stroke_ << e->position();
  if (tool_ == Tool::Brush) {
    Selection s;
    s.add(pickBrush(e->position()));
    session_.setSelection(s);
  }
}

void PointCloudView::mouseMoveEvent(QMouseEvent* e) {
  const QPoint delta = e->pos() - last_;
  last_ = e->pos();
  if (stroking_) {
    if (tool_ == Tool::Brush && aggregate_ > 1) {
      markAggregated(pickBrush(e->position()));
    } else if (tool_ == Tool::Brush) {
      Selection s = session_.selection();
      s.add(pickBrush(e->position()));
      session_.setSelection(s);
    } else if (tool_ == Tool::Lasso) {
      stroke_ << e->position();
    } else if (tool_ == Tool::Rectangle) {
      if (stroke_.size() > 1) stroke_.removeLast();
      stroke_ << e->position();
    }
    updateOverlay();
    render();
    return;
  }
  if (button_ == Qt::NoButton) {
    if (tool_ == Tool::Brush) {
      updateOverlay();
      render();
    }
    return;
  }
  const bool pan = button_ == Qt::MiddleButton || (e->modifiers() & Qt::ShiftModifier) ||
                   (button_ == Qt::RightButton && tool_ == Tool::Navigate);
  if (pan)
    camera_.pan(delta.x(), delta.y(), height());
  else
    camera_.orbit(delta.x(), delta.y());
  renderer()->ResetCameraClippingRange();
  render();
}

void PointCloudView::mouseReleaseEvent(QMouseEvent* e) {
  button_ = Qt::NoButton;
  if (!stroking_) {
    rest_timer_.start();
    return;
  }
  stroking_ = false;
  const QString tool = tool_ == Tool::Brush   ? tr("brush")
                       : tool_ == Tool::Lasso ? tr("lasso")
                                              : tr("rectangle");
  QPolygonF poly = stroke_;
  if (tool_ == Tool::Rectangle && stroke_.size() >= 2)
    poly = QPolygonF(QRectF(stroke_.first(), e->position()).normalized());
  if (aggregate_ > 1) {
    if (tool_ != Tool::Brush) markAggregated(pickPolygon(poly));
    applyAggregated(tool);
    updateOverlay();
    render();
    return;
  }
  if (tool_ == Tool::Lasso || tool_ == Tool::Rectangle) {
    Selection s;
    s.add(pickPolygon(poly));
    session_.setSelection(s);
  }
  const auto points = session_.selection().points;
  if (!points.empty()) session_.applyLabel(points, session_.targetLabel(), tool);
  updateOverlay();
  render();
}

void PointCloudView::wheelEvent(QWheelEvent* e) {
  beginInteraction();
  camera_.dolly(e->angleDelta().y() / 120.0);
  renderer()->ResetCameraClippingRange();
  render();
  rest_timer_.start();
}

double PointCloudView::measureFrameRate(int frames) {
  QElapsedTimer t;
  t.start();
  for (int k = 0; k < frames; ++k) {
    renderer()->GetActiveCamera()->Azimuth(1.0);
    renderWindow()->Render();
  }
  return frames * 1000.0 / std::max<qint64>(1, t.elapsed());
}

}  // namespace dynalabel::ui
