#pragma once
// Mouse control of a VTK camera from Qt events: orbit (left or right drag), pan (middle drag
// or shift), dolly (wheel), and presets (top view, behind the sensor, free orbit).
#include <Eigen/Core>

class vtkCamera;

namespace dynalabel::ui {

enum class CameraPreset { Top, FollowSensor, Orbit };

class CameraController {
 public:
  explicit CameraController(vtkCamera* camera) : camera_(camera) {}
  void orbit(double dx_pixels, double dy_pixels);
  void pan(double dx_pixels, double dy_pixels, int viewport_height);
  void dolly(double steps);
  /// Places the camera for `preset` around the sensor pose (position, heading).
  void apply(CameraPreset preset, const Eigen::Vector3d& sensor, double heading, double scale);

 private:
  vtkCamera* camera_;
};

}  // namespace dynalabel::ui
