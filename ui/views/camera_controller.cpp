#include "ui/views/camera_controller.hpp"

#include <cmath>

#include <vtkCamera.h>
#include <Eigen/Geometry>

namespace dynalabel::ui {

void CameraController::orbit(double dx, double dy) {
  camera_->Azimuth(-0.3 * dx);
  camera_->Elevation(0.3 * dy);
  camera_->OrthogonalizeViewUp();
  // Keep "up" up: elevation past the pole would flip the view.
  double up[3];
  camera_->GetViewUp(up);
  if (up[2] < 0.05) camera_->SetViewUp(0, 0, 1);
}

void CameraController::pan(double dx, double dy, int viewport_height) {
  double focal[3], pos[3], up[3];
  camera_->GetFocalPoint(focal);
  camera_->GetPosition(pos);
  camera_->GetViewUp(up);
  const Eigen::Vector3d f(focal[0], focal[1], focal[2]), p(pos[0], pos[1], pos[2]),
      u(up[0], up[1], up[2]);
  const Eigen::Vector3d view = (f - p).normalized();
  const Eigen::Vector3d right = view.cross(u).normalized();
  const double distance = (f - p).norm();
  const double per_pixel = 2.0 * distance * std::tan(camera_->GetViewAngle() * M_PI / 360.0) /
                           std::max(1, viewport_height);
  const Eigen::Vector3d shift = (-dx * right + dy * u.normalized()) * per_pixel;
  const Eigen::Vector3d new_focal = f + shift, new_position = p + shift;
  camera_->SetFocalPoint(new_focal.data());
  camera_->SetPosition(new_position.data());
}

void CameraController::dolly(double steps) {
  camera_->Dolly(std::pow(1.15, steps));
}

void CameraController::apply(CameraPreset preset, const Eigen::Vector3d& sensor, double heading,
                             double scale) {
  const Eigen::Vector3d forward(std::cos(heading), std::sin(heading), 0.0);
  switch (preset) {
    case CameraPreset::Top:
      camera_->SetFocalPoint(sensor.data());
      camera_->SetPosition(sensor.x(), sensor.y(), sensor.z() + 2.5 * scale);
      camera_->SetViewUp(forward.data());
      break;
    case CameraPreset::FollowSensor: {
      const Eigen::Vector3d eye =
          sensor - 0.6 * scale * forward + Eigen::Vector3d(0, 0, 0.35 * scale);
      const Eigen::Vector3d look = sensor + 0.5 * scale * forward;
      camera_->SetPosition(eye.data());
      camera_->SetFocalPoint(look.data());
      camera_->SetViewUp(0, 0, 1);
      break;
    }
    case CameraPreset::Orbit: {
      const Eigen::Vector3d eye = sensor + Eigen::Vector3d(-0.9 * scale, -0.9 * scale, 0.8 * scale);
      camera_->SetPosition(eye.data());
      camera_->SetFocalPoint(sensor.data());
      camera_->SetViewUp(0, 0, 1);
      break;
    }
  }
  camera_->SetClippingRange(0.05, 50.0 * scale);
}

}  // namespace dynalabel::ui
