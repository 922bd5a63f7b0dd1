# libFuzzer targets, one per reader. Built only with -DDYNALABEL_FUZZ_ONLY=ON and clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DDYNALABEL_FUZZ_ONLY=ON && cmake --build build-fuzz
#   build-fuzz/tests/fuzz/fuzz_pcd -max_total_time=20 tests/fuzz/corpus/pcd
set(DYNALABEL_FUZZERS velodyne_bin label_file kitti_poses kitti_calib times tum_trajectory pcd
    doals_indices point_info pointcloud2 label_table)
foreach(name IN LISTS DYNALABEL_FUZZERS)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE dynalabel_base dynalabel_ros_deps)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
