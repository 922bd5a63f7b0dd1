cmake_minimum_required(VERSION 3.22)
# C is needed: find_package(VTK) checks MPI::MPI_C (see design/PLATFORM.md).
project(dynalabel VERSION 0.1.0 DESCRIPTION "Automatic dynamic-object labelling for LiDAR sequences"
        LANGUAGES C CXX)

option(DYNALABEL_BUILD_GUI "Build the Qt 6 review GUI" ON)
option(DYNALABEL_BUILD_TESTS "Build the test suite" ON)
option(DYNALABEL_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(DYNALABEL_FUZZ_ONLY "Build only the parsers and their libFuzzer targets (needs clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CompilerWarnings)
include(EmbedFile)
include(Dependencies)

if(DYNALABEL_FUZZ_ONLY)
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()

include(GNUInstallDirs)
add_subdirectory(core)
add_subdirectory(app)
if(DYNALABEL_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(DYNALABEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(installer)
