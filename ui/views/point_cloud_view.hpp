#pragma once
// The VTK 3D view: the shown scan coloured like the range image (labels, intensity, height,
// range, the difference of two sets, a model's probability), or the last N scans aggregated in
// the world frame in the same colours (the paper's map figures), and the sensor's trajectory.
// The labeling tools work here too, on the points' screen positions; on an aggregated cloud a
// brush, lasso or rectangle labels the points of every shown scan as one undo step. While the
// camera moves an
// aggregated cloud is shown voxel-downsampled (at most 300k points), in full when it rests.
#include <set>
#include <utility>
#include <vector>

#include <vtkSmartPointer.h>
#include <QTimer>

#include "ui/label_colors.hpp"
#include "ui/views/camera_controller.hpp"
#include "ui/views/range_image_view.hpp"
#include "ui/views/vtk_render_widget.hpp"

class vtkActor;
class vtkActor2D;
class vtkPolyData;
class vtkUnsignedCharArray;

namespace dynalabel::ui {

class ProjectSession;

class PointCloudView : public VtkRenderWidget {
  Q_OBJECT
 public:
  explicit PointCloudView(ProjectSession& session, QWidget* parent = nullptr);
  ~PointCloudView() override;

  void setColorMode(ColorMode mode);
  void setTool(Tool tool);
  void setBrushRadius(int pixels) { brush_radius_ = pixels; }
  void setPointSize(int size);
  /// 1: the shown scan; more: that many scans up to the shown one, in the world frame.
  void setAggregation(int scans);
  int aggregation() const { return aggregate_; }
  void setCameraPreset(CameraPreset preset);
  void setShowTrajectory(bool show);
  /// The feature map a LOAM run built (grey) with the dynamic points it left out (red), in the
  /// world frame; drawn with the scans while setShowOdometryMap(true).
  void setOdometryMap(const std::vector<Eigen::Vector3f>& map,
                      const std::vector<Eigen::Vector3f>& discarded);
  void setShowOdometryMap(bool show);
  bool showingOdometryMap() const;
  std::size_t odometryMapPoints() const { return map_points_; }
  std::size_t odometryDiscardedPoints() const { return map_discarded_; }

  /// Renders `frames` frames while turning the camera; frames per second.
  double measureFrameRate(int frames);
  std::size_t shownPoints() const;
  bool showingLevelOfDetail() const { return lod_active_; }
  /// Widget position of a point of the shown scan (for tests driving the tools).
  QPointF widgetPosition(std::size_t point);
  /// Widget position of point `point` of scan `scan` in the aggregated cloud (NaN: not shown).
  QPointF aggregatedPosition(std::size_t scan, std::size_t point);
  double lastUpdateMs() const { return last_update_ms_; }

 protected:
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;

 private:
  void rebuild();
  void recolor();
  void buildAggregate();
  void updateTrajectory();
  void updateOverlay();
  void beginInteraction();
  void endInteraction();
  void projectPoints();
  std::vector<std::uint32_t> pickBrush(const QPointF& p) const;
  std::vector<std::uint32_t> pickPolygon(const QPolygonF& poly) const;
  std::int64_t nearestPoint(const QPointF& p, double max_pixels) const;
  /// Aggregated view: adds vertices to the stroke and shows them selected.
  void markAggregated(const std::vector<std::uint32_t>& vertices);
  /// Aggregated view: the stroke's points of every shown scan get the target class, one step.
  void applyAggregated(const QString& tool);

  ProjectSession& session_;
  ColorMode mode_ = ColorMode::Labels;
  Tool tool_ = Tool::Navigate;
  int brush_radius_ = 12;
  int aggregate_ = 1;
  CameraPreset preset_ = CameraPreset::Orbit;
  bool camera_placed_ = false;
  CameraController camera_;

  vtkSmartPointer<vtkPolyData> cloud_, lod_cloud_, trajectory_, overlay_, map_;
  vtkSmartPointer<vtkUnsignedCharArray> colors_;
  vtkSmartPointer<vtkActor> cloud_actor_, trajectory_actor_, sensor_actor_, map_actor_;
  std::size_t map_points_ = 0, map_discarded_ = 0;
  vtkSmartPointer<vtkActor2D> overlay_actor_;
  std::vector<std::uint32_t> vertex_point_;  ///< single-scan mode: vertex -> point index
  std::vector<std::int32_t> point_vertex_;   ///< point index -> vertex or -1 (hidden)
  /// Aggregated mode: each vertex's scan and point, and its world position (for the tools).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> aggregate_origin_;
  std::vector<Eigen::Vector3f> aggregate_world_;
  std::set<std::uint32_t> stroke_picked_;
  bool lod_active_ = false;
  QTimer rest_timer_;

  // Interaction
  Qt::MouseButton button_ = Qt::NoButton;
  QPoint last_;
  bool stroking_ = false;
  QPolygonF stroke_;
  std::vector<QPointF> screen_;  ///< per point, widget coordinates (NaN when behind)
  double last_update_ms_ = 0.0;
};

}  // namespace dynalabel::ui
