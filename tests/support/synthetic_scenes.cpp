#include "tests/support/synthetic_scenes.hpp"

#include "core/occupancy/labeler.hpp"
#include "core/segmentation/point_flags.hpp"

namespace dynalabel::test {

SyntheticScene::SyntheticScene() : world_(std::make_unique<sim::World>()) {
  world_->ground.reflectivity = 0.3;
  walk({0.0, 0.0}, {10.0, 0.0}, 0.0);
}

void SyntheticScene::addBox(const Eigen::Vector3d& center, const Eigen::Vector3d& size,
                            double reflectivity) {
  world_->static_surfaces.push_back({sim::Box{center, 0.5 * size, 0.0}, reflectivity});
  world_->buildBvh();
}

void SyntheticScene::addMovingBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& size, double speed) {
  sim::PingPongMotion motion;
  motion.a = a;
  motion.b = b;
  motion.speed = speed;
  world_->actors.push_back(std::make_unique<sim::MovingShape>(
      next_instance_++, sim::Box{Eigen::Vector3d::Zero(), 0.5 * size, 0.0}, motion, 0.5));
}

void SyntheticScene::addWalker(std::vector<sim::PathMotion::Waypoint> waypoints, double speed,
                               double height) {
  sim::PedestrianBody body;
  body.height = height;
  world_->actors.push_back(std::make_unique<sim::Pedestrian>(
      next_instance_++, sim::PathMotion(std::move(waypoints), speed), body));
}

void SyntheticScene::walk(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double speed) {
  sim::GaitConfig gait;
  gait.speed = speed;
  world_->sensor_path = sim::SensorPath({from, to}, false, gait, world_->ground);
}

std::unique_ptr<InMemorySequence> SyntheticScene::simulate(std::size_t scans,
                                                           double range_noise) const {
  sim::LidarNoise noise;
  noise.range_sigma_m = range_noise;
  noise.dropout = 0.0;
  const sim::LidarSimulator lidar(*world_, SensorModel::os1_64(), noise, 7);
  std::vector<Scan> out;
  std::vector<Labels> labels;
  for (std::size_t i = 0; i < scans; ++i) {
    sim::SimulatedScan s = lidar.simulate(i, 0.1 * static_cast<double>(i + 1));
    out.push_back(std::move(s.scan));
    labels.push_back(std::move(s.labels));
  }
  return std::make_unique<InMemorySequence>(SensorModel::os1_64(), std::move(out),
                                            std::move(labels));
}

MovingScore labelAndScore(const Sequence& sequence, const occupancy::LabelerConfig& config,
                          std::size_t first_scan) {
  MovingScore score;
  occupancy::Labeler labeler(sequence, config);
  labeler.run({}, [&](occupancy::LabeledScan&& s) {
    if (s.index < first_scan) return;
    const auto truth = sequence.readLabels(s.index);
    for (std::size_t i = 0; i < s.labels.size(); ++i) {
      const bool moving = label::isMoving((*truth)[i]);
      const bool found = label::isMoving(s.labels[i]);
      if (moving) {
        ++score.moving_truth;
        score.moving_found += found;
      } else if (label::classOf((*truth)[i]) != label::kUnlabeled) {
        ++score.static_points;
        score.false_moving += found;
        score.false_candidates += (s.flags[i] & segmentation::flag::kCandidate) ? 1 : 0;
      }
    }
  });
  return score;
}

}  // namespace dynalabel::test
