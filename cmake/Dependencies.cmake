# Every third-party dependency is found here, in one place (see design/PLATFORM.md for the traps).
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# ROS 1 bag reading without a ROS install: find_package(rosbag_storage) runs ament's python,
# which the default python3 here lacks, so the libraries are found one by one.
set(DYNALABEL_ROS_LIBS rosbag_storage rostime roscpp_serialization cpp_common console_bridge roslz4)
set(DYNALABEL_ROSBAG_LIBRARIES "")
foreach(lib IN LISTS DYNALABEL_ROS_LIBS)
  find_library(DYNALABEL_LIB_${lib} NAMES ${lib} REQUIRED)
  list(APPEND DYNALABEL_ROSBAG_LIBRARIES ${DYNALABEL_LIB_${lib}})
endforeach()
add_library(dynalabel_ros_deps INTERFACE)
target_link_libraries(dynalabel_ros_deps INTERFACE ${DYNALABEL_ROSBAG_LIBRARIES})
target_include_directories(dynalabel_ros_deps SYSTEM INTERFACE
  /usr/include/pluginlib /usr/include/class_loader /usr/include/rcutils /usr/include/rcpputils
  /usr/include/ament_index_cpp)

if(DYNALABEL_FUZZ_ONLY)
  return()
endif()

find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(Ceres 2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(Torch REQUIRED)
find_package(OpenMP)

if(DYNALABEL_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent Charts Test LinguistTools)
  # Only VTK's non-Qt modules: its Qt module is built against Qt 5 on Debian 12.
  find_package(VTK 9.1 REQUIRED COMPONENTS RenderingOpenGL2 RenderingCore InteractionStyle
               RenderingFreeType CommonCore CommonDataModel CommonColor IOImage FiltersSources
               RenderingAnnotation)
  set(DYNALABEL_VTK_TARGETS VTK::RenderingOpenGL2 VTK::RenderingCore VTK::InteractionStyle
      VTK::RenderingFreeType VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::IOImage
      VTK::FiltersSources VTK::RenderingAnnotation)
endif()

if(DYNALABEL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  # PCL is used by the tests only: the reference implementation of the PCD format, and the
  # library the hand-written building blocks are benchmarked against (bench_libraries).
  find_package(PCL 1.13 QUIET COMPONENTS common io filters sample_consensus segmentation search
               kdtree registration features)
  if(PCL_FOUND)
    # PCL's imported targets list VTK's Qt 5 modules; scrub them so nothing links Qt 5.
    foreach(pcl_target pcl_common pcl_io pcl_io_ply pcl_octree pcl_filters pcl_sample_consensus
            pcl_segmentation pcl_search pcl_kdtree pcl_registration pcl_features pcl_ml)
      if(TARGET ${pcl_target})
        get_target_property(links ${pcl_target} INTERFACE_LINK_LIBRARIES)
        if(links)
          list(FILTER links EXCLUDE REGEX "Qt")
          set_target_properties(${pcl_target} PROPERTIES INTERFACE_LINK_LIBRARIES "${links}")
        endif()
      endif()
    endforeach()
  endif()
endif()
if(DYNALABEL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
