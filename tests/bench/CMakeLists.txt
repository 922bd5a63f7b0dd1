# Google Benchmark targets: run them directly, e.g. build/tests/bench/bench_simulator.
# Report figures as ratios against a baseline measured in the same run.
function(dynalabel_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dynalabel_core benchmark::benchmark benchmark::benchmark_main)
  dynalabel_set_warnings(${name})
endfunction()

dynalabel_add_benchmark(bench_simulator bench_simulator.cpp)
dynalabel_add_benchmark(bench_labeler bench_labeler.cpp)
dynalabel_add_benchmark(bench_store bench_store.cpp)
dynalabel_add_benchmark(bench_odometry bench_odometry.cpp)
if(DYNALABEL_BUILD_GUI)
  add_executable(bench_view bench_view.cpp)
  target_link_libraries(bench_view PRIVATE dynalabel_ui benchmark::benchmark ${DYNALABEL_VTK_TARGETS})
  vtk_module_autoinit(TARGETS bench_view MODULES ${DYNALABEL_VTK_TARGETS})
endif()
dynalabel_add_benchmark(bench_learning bench_learning.cpp)
target_link_libraries(bench_learning PRIVATE dynalabel_learning)

# The hand-written building blocks against PCL's (docs/ARCHITECTURE.md, "Libraries").
if(PCL_FOUND)
  dynalabel_add_benchmark(bench_libraries bench_libraries.cpp)
  target_link_libraries(bench_libraries PRIVATE pcl_io pcl_filters pcl_segmentation
                        pcl_registration pcl_search pcl_kdtree pcl_sample_consensus pcl_common)
  # GCC 12 flags Eigen's SSE loads inside PCL's ICP templates, instantiated in this file.
  target_compile_options(bench_libraries PRIVATE -Wno-array-bounds)
endif()
