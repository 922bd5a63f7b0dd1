#pragma once
// A Qt 6 widget that hosts a plain VTK render window as a native child window (VTK's own Qt
// widget is built for Qt 5 on Debian 12). Qt delivers the input events; VTK only draws.
#include <vtkSmartPointer.h>
#include <QWidget>

class vtkRenderWindow;
class vtkRenderer;

namespace dynalabel::ui {

class VtkRenderWidget : public QWidget {
  Q_OBJECT
 public:
  explicit VtkRenderWidget(QWidget* parent = nullptr);
  ~VtkRenderWidget() override;

  vtkRenderWindow* renderWindow() const;
  vtkRenderer* renderer() const;
  /// Draws now (when the window is up); returns the time it took in milliseconds.
  double render();
  /// The last frame as an image (read back from VTK, not from the screen).
  QImage grabFrame();
  QPaintEngine* paintEngine() const override { return nullptr; }

 protected:
  void showEvent(QShowEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void paintEvent(QPaintEvent*) override;

 private:
  /// Gives VTK the widget's size in device pixels.
  void syncSize();

  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  bool attached_ = false;
};

}  // namespace dynalabel::ui
