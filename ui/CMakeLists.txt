# dynalabel_ui: the Qt 6 review and correction GUI. VTK is embedded through a native child window
# with VTK's non-Qt modules only (its Qt module is built against Qt 5 on Debian 12).
set(CMAKE_AUTOMOC ON)

add_library(dynalabel_ui STATIC
  app_settings.cpp
  command_line.cpp
  translations.cpp
  label_colors.cpp
  class_names.cpp
  recall_by_distance.cpp
  session/scan_cache.cpp
  session/project_session.cpp
  session/edit_command.cpp
  session/selection.cpp
  views/range_image_view.cpp
  views/cluster_pick.cpp
  views/vtk_render_widget.cpp
  views/point_cloud_view.cpp
  views/color_legend.cpp
  views/camera_controller.cpp
  panels/timeline_widget.cpp
  panels/sets_dock.cpp
  panels/set_names.cpp
  panels/history_dock.cpp
  panels/review_dock.cpp
  panels/overview_dock.cpp
  panels/track_dock.cpp
  panels/jobs_dock.cpp
  panels/trajectory_dock.cpp
  jobs/job_runner.cpp
  jobs/gui_jobs.cpp
  dialogs/export_dialog.cpp
  dialogs/settings_dialog.cpp
  dialogs/labeler_parameters.cpp
  dialogs/shortcuts_dialog.cpp
  dialogs/train_dialog.cpp
  demo.cpp
  main_window.cpp
  main_window_jobs.cpp
)
target_include_directories(dynalabel_ui PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(dynalabel_ui
  PUBLIC dynalabel_core dynalabel_learning dynalabel_pipeline Qt6::Widgets Qt6::Concurrent Qt6::Charts VTK::CommonCore
  PRIVATE ${DYNALABEL_VTK_TARGETS} nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS dynalabel_ui MODULES ${DYNALABEL_VTK_TARGETS})
dynalabel_set_warnings(dynalabel_ui)

# Resources and the German translation are compiled in; for a static library Qt links them
# through object libraries, so every executable using dynalabel_ui has them.
qt_add_resources(dynalabel_ui "dynalabel_resources" PREFIX "/icons" BASE "${PROJECT_SOURCE_DIR}/resources/icons"
  FILES "${PROJECT_SOURCE_DIR}/resources/icons/dynalabel.svg")

# German translation, compiled into the binary (the .ts lists every user-visible string).
qt_add_translations(dynalabel_ui
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/dynalabel_de.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)
