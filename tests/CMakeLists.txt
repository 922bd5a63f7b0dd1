# Test suite: unit tests (GoogleTest), end-to-end tests of the CLI, benchmarks, fuzz targets.
set(DYNALABEL_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the real test data (kitti00-first6); tests that need it skip when absent")

add_library(dynalabel_test_support STATIC support/test_support.cpp support/synthetic_scenes.cpp)
target_link_libraries(dynalabel_test_support PUBLIC dynalabel_core GTest::gtest)
target_compile_definitions(dynalabel_test_support PUBLIC
  DYNALABEL_SHARED_DATA="${DYNALABEL_SHARED_DATA}"
  DYNALABEL_CLI="$<TARGET_FILE:dynalabel-cli>")

include(GoogleTest)
# dynalabel_add_unit_test(name source... [LIBS lib...] [LABEL unit|e2e|ui])
function(dynalabel_add_unit_test name)
  cmake_parse_arguments(T "" "LABEL" "LIBS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE dynalabel_test_support GTest::gtest_main ${T_LIBS})
  dynalabel_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${T_LABEL})
endfunction()

add_subdirectory(unit)
add_subdirectory(e2e)
if(DYNALABEL_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(DYNALABEL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
