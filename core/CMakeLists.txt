# dynalabel's core: no Qt, no UI. Split so heavy dependencies stay where they are needed:
#   dynalabel_base     data model, geometry and every file format (what the fuzzers build)
#   dynalabel_core     simulator, labeler, segmentation, evaluation, odometry, store, jobs
#   dynalabel_learning 3D-MiniNet on libtorch
#   dynalabel_pipeline one function per user action over a project (CLI and GUI call these)

add_library(dynalabel_base STATIC
  common/error.cpp
  common/file_util.cpp
  common/text_parse.cpp
  geometry/pose.cpp
  geometry/trajectory.cpp
  geometry/cell_index.cpp
  geometry/voxel_filter.cpp
  scan/scan.cpp
  scan/deskew.cpp
  scan/scan_in_world.cpp
  scan/sequence.cpp
  scan/sequence_with_trajectory.cpp
  scan/label_table.cpp
  scan/sensor_model.cpp
  scan/range_image.cpp
  scan/image_coordinates.cpp
  scan/range_residual.cpp
  scan/sweep_coverage.cpp
  io/kitti_files.cpp
  io/trajectory_io.cpp
  io/semantic_kitti.cpp
  io/point_fields.cpp
  io/pcd.cpp
  io/pcd_directory.cpp
  io/doals_indices.cpp
  io/rosbag/pointcloud2.cpp
  io/rosbag/transform_tree.cpp
  io/rosbag/doals_bag.cpp
  io/open_sequence.cpp
  io/label_folder.cpp
)
dynalabel_embed_text(dynalabel_base "${PROJECT_SOURCE_DIR}/resources/label_classes.yaml" label_classes_yaml)
target_include_directories(dynalabel_base PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(dynalabel_base
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json dynalabel_ros_deps Threads::Threads)
dynalabel_set_warnings(dynalabel_base)

if(DYNALABEL_FUZZ_ONLY)
  return()
endif()

add_library(dynalabel_core STATIC
  jobs/job.cpp
  sim/primitives.cpp
  sim/shape.cpp
  sim/bvh.cpp
  sim/ground.cpp
  sim/motion.cpp
  sim/actors.cpp
  sim/sensor_path.cpp
  sim/town.cpp
  sim/avenue.cpp
  sim/canopy.cpp
  sim/lidar_simulator.cpp
  sim/simulate_sequence.cpp
  registration/point_kd_tree.cpp
  registration/point_to_plane_icp.cpp
  registration/trajectory_refinement.cpp
  occupancy/labeler_config.cpp
  occupancy/range_choice.cpp
  occupancy/voxel_grid.cpp
  occupancy/prepared_scan.cpp
  occupancy/integrator.cpp
  occupancy/dynamic_clusters.cpp
  occupancy/labeler.cpp
  segmentation/ground_removal.cpp
  segmentation/euclidean_clustering.cpp
  segmentation/range_image_clustering.cpp
  tracking/object_registration.cpp
  tracking/tracker.cpp
  tracking/track_extension.cpp
  tracking/track_json.cpp
  evaluation/segmentation_metrics.cpp
  evaluation/travelled_objects.cpp
  evaluation/sequence_evaluation.cpp
  evaluation/trajectory_metrics.cpp
  odometry/loam_features.cpp
  odometry/feature_cloud_ops.cpp
  odometry/pose_solver.cpp
  odometry/scan_to_scan.cpp
  odometry/feature_map.cpp
  odometry/scan_to_map.cpp
  odometry/loam.cpp
  odometry/odometry_run.cpp
  store/sqlite.cpp
  store/schema.cpp
  store/label_codec.cpp
  store/project.cpp
  store/project_label_sets.cpp
  store/project_journal.cpp
  store/project_reviews.cpp
  store/project_runs.cpp
)
target_link_libraries(dynalabel_core
  PUBLIC dynalabel_base Threads::Threads
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp nanoflann::nanoflann Ceres::ceres SQLite::SQLite3 PkgConfig::ZSTD)
dynalabel_set_warnings(dynalabel_core)

# 3D-MiniNet on libtorch, kept apart: its headers are heavy.
add_library(dynalabel_learning STATIC
  learning/mininet.cpp
  learning/network_input.cpp
  learning/model_file.cpp
  learning/lovasz_loss.cpp
  learning/trainer.cpp
  learning/training_start.cpp
  learning/training_samples.cpp
  learning/moving_probability.cpp
  learning/validation.cpp
  learning/batchnorm_statistics.cpp
  learning/weight_average.cpp
  learning/best_epoch.cpp
  learning/tensor_list_archive.cpp
  learning/training_checkpoint.cpp
  learning/training_random_state.cpp
  learning/sensor_height_view.cpp
  learning/predictor.cpp
  learning/knn_vote.cpp
  learning/temporal_fusion.cpp
  learning/starter_model.cpp
)
target_link_libraries(dynalabel_learning PUBLIC dynalabel_core ${TORCH_LIBRARIES} PRIVATE nlohmann_json::nlohmann_json)
target_precompile_headers(dynalabel_learning PRIVATE <torch/torch.h>)
set_source_files_properties(learning/starter_model.cpp PROPERTIES
  SKIP_PRECOMPILE_HEADERS ON
  COMPILE_DEFINITIONS "DYNALABEL_SOURCE_MODELS=\"${PROJECT_SOURCE_DIR}/models\"")
dynalabel_set_warnings(dynalabel_learning)

# The user actions: read from and write to the store around the methods above.
add_library(dynalabel_pipeline STATIC
  pipeline/import_sequence.cpp
  pipeline/label_sequence.cpp
  pipeline/evaluate_sets.cpp
  pipeline/train_model.cpp
  pipeline/infer_sequence.cpp
  pipeline/residual_poses.cpp
  pipeline/odometry_in_project.cpp
  pipeline/dataset_export.cpp
  pipeline/project_overview.cpp
  pipeline/track_edit.cpp
  pipeline/labeller_doubt.cpp
)
target_link_libraries(dynalabel_pipeline PUBLIC dynalabel_core dynalabel_learning
  PRIVATE nlohmann_json::nlohmann_json)
dynalabel_set_warnings(dynalabel_pipeline)
