#pragma once
// The range-intensity image of the shown scan (rings x columns, as in the paper's figures):
// intensity, range, labels over intensity, or the difference of two label sets. Wheel zooms,
// right or middle drag pans; the labeling tools work on its pixels; hovering reports the point.
#include <QImage>
#include <QWidget>

#include "ui/label_colors.hpp"

namespace dynalabel::ui {

class ProjectSession;
enum class Tool { Navigate, Brush, Lasso, Rectangle, ClusterPick };

class RangeImageView : public QWidget {
  Q_OBJECT
 public:
  explicit RangeImageView(ProjectSession& session, QWidget* parent = nullptr);

  void setColorMode(ColorMode mode);
  ColorMode colorMode() const { return mode_; }
  void setTool(Tool tool) {
    tool_ = tool;
    update();
  }
  void setBrushRadius(int pixels) {
    brush_radius_ = pixels;
    update();
  }
  /// The shown image (rows scaled for display), for tests and screenshots.
  const QImage& image() const { return image_; }
  /// Widget position of a point's pixel centre (for tests driving the tools).
  QPointF widgetPosition(int ring, int column) const;
  /// Time of the last recolouring after a label change, milliseconds.
  double lastUpdateMs() const { return last_update_ms_; }

 signals:
  void hovered(const QString& description);

 protected:
  void paintEvent(QPaintEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void leaveEvent(QEvent*) override;

 private:
  void rebuild();
  void recolorPoints(const std::vector<std::uint32_t>& points);
  QPointF toPixel(const QPointF& widget) const;  ///< (column, ring) coordinates
  QTransform transform() const;
  std::vector<std::uint32_t> pointsUnderBrush(const QPointF& pixel) const;
  std::vector<std::uint32_t> pointsInPolygon(const QPolygonF& pixels) const;
  void finishStroke(const QString& description);

  ProjectSession& session_;
  ColorMode mode_ = ColorMode::Labels;
  Tool tool_ = Tool::Navigate;
  int brush_radius_ = 3;
  QImage image_;
  float intensity_scale_ = 1.0f;
  double zoom_ = 1.0;  ///< horizontal pixels per column at zoom 1 fit the widget
  QPointF pan_{0.0, 0.0};
  QPoint drag_start_;
  bool panning_ = false, stroking_ = false;
  QPolygonF stroke_;  ///< in pixel coordinates
  QPointF cursor_;
  double last_update_ms_ = 0.0;
};

}  // namespace dynalabel::ui
