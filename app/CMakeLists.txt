add_executable(dynalabel-cli
  cli/main.cpp
  cli/cli_common.cpp
  cli/command_simulate.cpp
  cli/command_info.cpp
  cli/command_label.cpp
  cli/command_eval.cpp
  cli/command_import.cpp
  cli/command_export.cpp
  cli/command_learning.cpp
  cli/command_odometry.cpp
  cli/command_report.cpp
)
target_link_libraries(dynalabel-cli PRIVATE dynalabel_core dynalabel_learning dynalabel_pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(dynalabel-cli PRIVATE DYNALABEL_VERSION="${PROJECT_VERSION}")
# `report` draws its IoU plots with Qt's raster painter where Qt is (offscreen, no display).
if(DYNALABEL_BUILD_GUI)
  target_sources(dynalabel-cli PRIVATE cli/iou_plot.cpp)
  target_link_libraries(dynalabel-cli PRIVATE Qt6::Gui)
  target_compile_definitions(dynalabel-cli PRIVATE DYNALABEL_HAS_QT_PLOT)
endif()
dynalabel_set_warnings(dynalabel-cli)
install(TARGETS dynalabel-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
# The starter model (scripts/train-starter-model), found beside the installed executable.
install(FILES ${PROJECT_SOURCE_DIR}/models/starter-tiny.pt
              ${PROJECT_SOURCE_DIR}/models/starter-tiny-compare.pt
        DESTINATION ${CMAKE_INSTALL_DATADIR}/dynalabel/models COMPONENT cli)

if(DYNALABEL_BUILD_GUI)
  add_executable(dynalabel gui/main.cpp)
  target_link_libraries(dynalabel PRIVATE dynalabel_ui)
  target_compile_definitions(dynalabel PRIVATE DYNALABEL_VERSION="${PROJECT_VERSION}")
  dynalabel_set_warnings(dynalabel)
  install(TARGETS dynalabel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gui)
endif()
