dynalabel_add_unit_test(test_cli_foundation test_cli_foundation.cpp LABEL e2e)
add_test(NAME package_installs_and_runs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(package_installs_and_runs PROPERTIES LABELS e2e TIMEOUT 600)
dynalabel_add_unit_test(test_cli_labeler test_cli_labeler.cpp LABEL e2e)
dynalabel_add_unit_test(test_cli_project test_cli_project.cpp LABEL e2e)
dynalabel_add_unit_test(test_cli_learning test_cli_learning.cpp LABEL e2e LIBS dynalabel_learning)
dynalabel_add_unit_test(test_cli_odometry test_cli_odometry.cpp LABEL e2e)

find_package(Python3 COMPONENTS Interpreter REQUIRED)
dynalabel_add_unit_test(test_cli_foreign_writers test_cli_foreign_writers.cpp LABEL e2e)
target_compile_definitions(test_cli_foreign_writers PRIVATE
  DYNALABEL_PYTHON="${Python3_EXECUTABLE}"
  DYNALABEL_FOREIGN_WRITER="${CMAKE_CURRENT_SOURCE_DIR}/writers/foreign_kitti_writer.py")
dynalabel_add_unit_test(test_cli_real_clips test_cli_real_clips.cpp LABEL e2e)
dynalabel_add_unit_test(test_cli_temporal_fusion test_cli_temporal_fusion.cpp LABEL e2e)
dynalabel_add_unit_test(test_cli_starter_model test_cli_starter_model.cpp LABEL e2e LIBS dynalabel_learning)
target_compile_definitions(test_cli_starter_model PRIVATE DYNALABEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
