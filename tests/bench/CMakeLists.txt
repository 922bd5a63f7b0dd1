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
