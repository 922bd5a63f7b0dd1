// dynalabel's hand-written building blocks against PCL's, on the same simulated 64 x 2048 scan
// in the same run (docs/ARCHITECTURE.md, "Libraries", keeps the table): reading a binary PCD,
// voxel filtering, the ground plane, Euclidean clustering and ICP. Counters say what each
// produced, so a faster one that does less is visible as such.
#include <filesystem>
#include <fstream>

#include <benchmark/benchmark.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "core/common/file_util.hpp"
#include "core/geometry/voxel_filter.hpp"
#include "core/io/pcd.hpp"
#include "core/registration/point_to_plane_icp.hpp"
#include "core/scan/scan_in_world.hpp"
#include "core/segmentation/euclidean_clustering.hpp"
#include "core/segmentation/ground_removal.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"

namespace {
using namespace dynalabel;

/// Two consecutive scans of the simulated crowd (OS1-64), in the world frame.
struct Scene {
  std::unique_ptr<InMemorySequence> sequence;
  ScanInWorld first, second;
  std::vector<std::uint8_t> in_range;    ///< of `first`: 0.5-30 m
  std::vector<std::int32_t> off_ground;  ///< of `first`: in range, not ground, within 15 m
  std::filesystem::path pcd_file;
  Pose first_from_second;  ///< the true motion between the two scans
};

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const auto& p : points) cloud->push_back({p.x(), p.y(), p.z()});
  return cloud;
}

const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    const auto world = sim::buildTown({sim::Scenario::Crowd, 1, 10.0, {}});
    const sim::LidarSimulator lidar(*world, SensorModel::os1_64(), sim::LidarNoise{}, 1);
    std::vector<Scan> scans;
    for (std::size_t i = 0; i < 2; ++i)
      scans.push_back(lidar.simulate(i, 0.1 * static_cast<double>(i + 1)).scan);
    out.sequence = std::make_unique<InMemorySequence>(SensorModel::os1_64(), scans);
    const Eigen::Vector3d offset = scans[0].pose.translation();
    out.first = readScanInWorld(*out.sequence, 0, offset, true);
    out.second = readScanInWorld(*out.sequence, 1, offset, true);
    out.first_from_second = scans[0].pose.inverse() * scans[1].pose;
    out.in_range.assign(out.first.points.size(), 0);
    for (std::size_t i = 0; i < out.first.points.size(); ++i) {
      const float r = out.first.scan.range(i);
      out.in_range[i] = r >= 0.5f && r <= 30.0f ? 1 : 0;
    }
    const auto surface = segmentation::detectGroundAndCeiling(
        out.first.points, out.in_range, out.first.image, out.first.origin, {});
    for (std::size_t i = 0; i < out.first.points.size(); ++i)
      if (out.in_range[i] && surface[i] == segmentation::Surface::None &&
          out.first.scan.range(i) < 15.0f)
        out.off_ground.push_back(static_cast<std::int32_t>(i));
    out.pcd_file = std::filesystem::temp_directory_path() / "dynalabel-bench-scan.pcd";
    const auto bytes = io::encodePcd(scans[0], nullptr, io::PcdEncoding::Binary);
    std::ofstream(out.pcd_file, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<long>(bytes.size()));
    return out;
  }();
  return s;
}

// --- Reading a binary PCD file ----------------------------------------------------------------
void BM_PcdRead_Dynalabel(benchmark::State& state) {
  const auto& s = scene();
  for (auto _ : state) {
    const auto bytes = readBinaryFile(s.pcd_file);
    const auto cloud = io::parsePcd(bytes.data(), bytes.size(), s.pcd_file.string(), 0);
    benchmark::DoNotOptimize(cloud.points.scan.xyz.data());
    state.counters["points"] = static_cast<double>(cloud.points.scan.size());
  }
}
BENCHMARK(BM_PcdRead_Dynalabel)->Unit(benchmark::kMillisecond);

void BM_PcdRead_Pcl(benchmark::State& state) {
  const auto& s = scene();
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZI> cloud;
    pcl::io::loadPCDFile(s.pcd_file.string(), cloud);
    benchmark::DoNotOptimize(cloud.points.data());
    state.counters["points"] = static_cast<double>(cloud.size());
  }
}
BENCHMARK(BM_PcdRead_Pcl)->Unit(benchmark::kMillisecond);

// --- Voxel filter (0.2 m): first point per voxel here, the centroid in PCL ----------------------
void BM_VoxelFilter_Dynalabel(benchmark::State& state) {
  const auto& s = scene();
  for (auto _ : state) {
    const auto kept = voxelDownsample(s.first.points, 0.2f);
    state.counters["kept"] = static_cast<double>(kept.size());
  }
}
BENCHMARK(BM_VoxelFilter_Dynalabel)->Unit(benchmark::kMillisecond);

void BM_VoxelFilter_Pcl(benchmark::State& state) {
  const auto cloud = toPcl(scene().first.points);
  for (auto _ : state) {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(0.2f, 0.2f, 0.2f);
    pcl::PointCloud<pcl::PointXYZ> kept;
    grid.filter(kept);
    state.counters["kept"] = static_cast<double>(kept.size());
  }
}
BENCHMARK(BM_VoxelFilter_Pcl)->Unit(benchmark::kMillisecond);

// --- Ground: the labeller's step (RANSAC within 30 deg, then growth over the range image) against
// PCL's RANSAC for a plane perpendicular to z alone (no growth: it misses sloped ground) --------
void BM_Ground_Dynalabel(benchmark::State& state) {
  const auto& s = scene();
  for (auto _ : state) {
    const auto surface = segmentation::detectGroundAndCeiling(s.first.points, s.in_range,
                                                              s.first.image, s.first.origin, {});
    state.counters["ground"] = static_cast<double>(
        std::count(surface.begin(), surface.end(), segmentation::Surface::Ground));
  }
}
BENCHMARK(BM_Ground_Dynalabel)->Unit(benchmark::kMillisecond);

void BM_Ground_PclRansacOnly(benchmark::State& state) {
  const auto& s = scene();
  std::vector<Eigen::Vector3f> used;
  for (std::size_t i = 0; i < s.first.points.size(); ++i)
    if (s.in_range[i]) used.push_back(s.first.points[i]);
  const auto cloud = toPcl(used);
  for (auto _ : state) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setAxis(Eigen::Vector3f::UnitZ());
    seg.setEpsAngle(30.0 * M_PI / 180.0);
    seg.setDistanceThreshold(0.25);
    seg.setMaxIterations(100);
    seg.setInputCloud(cloud);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients model;
    seg.segment(inliers, model);
    state.counters["ground"] = static_cast<double>(inliers.indices.size());
  }
}
BENCHMARK(BM_Ground_PclRansacOnly)->Unit(benchmark::kMillisecond);

// --- Euclidean clustering (0.6 m, the paper's 2 x voxel) of the off-ground points within 15 m ---
void BM_EuclideanClusters_Dynalabel(benchmark::State& state) {
  const auto& s = scene();
  for (auto _ : state) {
    const auto ids = segmentation::euclideanClusters(s.first.points, s.off_ground, 0.6f);
    state.counters["clusters"] =
        ids.empty() ? 0.0 : static_cast<double>(*std::max_element(ids.begin(), ids.end()) + 1);
    state.counters["points"] = static_cast<double>(ids.size());
  }
}
BENCHMARK(BM_EuclideanClusters_Dynalabel)->Unit(benchmark::kMillisecond);

void BM_EuclideanClusters_Pcl(benchmark::State& state) {
  const auto& s = scene();
  std::vector<Eigen::Vector3f> members;
  for (auto i : s.off_ground) members.push_back(s.first.points[static_cast<std::size_t>(i)]);
  const auto cloud = toPcl(members);
  for (auto _ : state) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(cloud);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(0.6);
    ec.setMinClusterSize(1);
    ec.setMaxClusterSize(static_cast<int>(cloud->size()));
    ec.setSearchMethod(tree);
    ec.setInputCloud(cloud);
    std::vector<pcl::PointIndices> clusters;
    ec.extract(clusters);
    state.counters["clusters"] = static_cast<double>(clusters.size());
    state.counters["points"] = static_cast<double>(cloud->size());
  }
}
BENCHMARK(BM_EuclideanClusters_Pcl)->Unit(benchmark::kMillisecond);

// --- ICP between the two scans (sensor frames; the true motion is known) ------------------------
double translationError(const Pose& estimate, const Pose& truth) {
  return (estimate.translation() - truth.translation()).norm();
}

void BM_Icp_DynalabelPointToPlane(benchmark::State& state) {
  const auto& s = scene();
  const auto target_points = voxelDownsample(s.first.scan.xyz, 0.15f);
  const auto source = voxelDownsample(s.second.scan.xyz, 0.4f);
  for (auto _ : state) {
    const registration::PlanarTarget target(target_points);
    const auto r = registration::alignPointToPlane(source, target, Pose::Identity());
    state.counters["error_m"] = translationError(r.target_from_source, s.first_from_second);
  }
}
BENCHMARK(BM_Icp_DynalabelPointToPlane)->Unit(benchmark::kMillisecond);

void BM_Icp_PclPointToPoint(benchmark::State& state) {
  const auto& s = scene();
  const auto target = toPcl(voxelDownsample(s.first.scan.xyz, 0.15f));
  const auto source = toPcl(voxelDownsample(s.second.scan.xyz, 0.4f));
  for (auto _ : state) {
    pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
    icp.setInputSource(source);
    icp.setInputTarget(target);
    icp.setMaxCorrespondenceDistance(1.0);
    icp.setMaximumIterations(20);
    pcl::PointCloud<pcl::PointXYZ> aligned;
    icp.align(aligned);
    Pose estimate = Pose::Identity();
    estimate.matrix() = icp.getFinalTransformation().cast<double>();
    state.counters["error_m"] = translationError(estimate, s.first_from_second);
  }
}
BENCHMARK(BM_Icp_PclPointToPoint)->Unit(benchmark::kMillisecond);

}  // namespace
