#include "ui/views/vtk_render_widget.hpp"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <QElapsedTimer>
#include <QImage>

namespace dynalabel::ui {

VtkRenderWidget::VtkRenderWidget(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_NativeWindow);
  setAttribute(Qt::WA_PaintOnScreen);
  setAttribute(Qt::WA_NoSystemBackground);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);
  window_ = vtkSmartPointer<vtkRenderWindow>::New();
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0.06, 0.07, 0.1);
  window_->AddRenderer(renderer_);
  window_->SetMultiSamples(0);
}

vtkRenderWindow* VtkRenderWidget::renderWindow() const {
  return window_;
}
vtkRenderer* VtkRenderWidget::renderer() const {
  return renderer_;
}

VtkRenderWidget::~VtkRenderWidget() {
  if (attached_) window_->Finalize();
}

void VtkRenderWidget::showEvent(QShowEvent*) {
  if (!attached_) {
    window_->SetWindowId(reinterpret_cast<void*>(winId()));
    attached_ = true;
  }
  syncSize();
}

void VtkRenderWidget::resizeEvent(QResizeEvent*) {
  syncSize();
  if (attached_ && isVisible()) render();
}

void VtkRenderWidget::syncSize() {
  const qreal dpr = devicePixelRatioF();
  const int w = static_cast<int>(width() * dpr), h = static_cast<int>(height() * dpr);
  // Before its first render VTK has a window id but no display: its X window class would resize
  // through a null display (a resize from a dock animation right after showing crashed). Then
  // only the size is recorded, and the first render creates the context at that size.
  if (attached_ && !window_->GetGenericDisplayId())
    window_->vtkWindow::SetSize(w, h);
  else
    window_->SetSize(w, h);
}

void VtkRenderWidget::paintEvent(QPaintEvent*) {
  if (attached_) window_->Render();
}

double VtkRenderWidget::render() {
  if (!attached_ || !isVisible()) return 0.0;
  QElapsedTimer t;
  t.start();
  window_->Render();
  return static_cast<double>(t.nsecsElapsed()) / 1e6;
}

QImage VtkRenderWidget::grabFrame() {
  if (!attached_) return {};
  render();
  const int* size = window_->GetSize();
  auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window_->GetRGBACharPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  QImage image(pixels->GetPointer(0), size[0], size[1], QImage::Format_RGBA8888);
  return image.mirrored().copy();  // VTK's rows start at the bottom
}

}  // namespace dynalabel::ui
