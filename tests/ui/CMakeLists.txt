# Widget tests: a real X server (Xvfb, started by scripts/test) and Mesa render VTK.
set(CMAKE_AUTOMOC ON)
add_executable(test_gui test_gui.cpp)
target_link_libraries(test_gui PRIVATE dynalabel_ui Qt6::Test)
add_test(NAME gui COMMAND test_gui)
set_tests_properties(gui PROPERTIES LABELS ui TIMEOUT 900
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;DYNALABEL_TEST_ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts")
add_test(NAME german_translation_complete
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/translation_complete.sh ${PROJECT_SOURCE_DIR}/translations/dynalabel_de.ts)
set_tests_properties(german_translation_complete PROPERTIES LABELS ui)

# One action through the CLI and through the GUI's job: the same stored results.
add_executable(test_shared_actions test_shared_actions.cpp)
target_link_libraries(test_shared_actions PRIVATE dynalabel_ui dynalabel_test_support GTest::gtest_main)
dynalabel_set_warnings(test_shared_actions)
gtest_discover_tests(test_shared_actions DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

# The annotator's correction loop on a small simulated crowd (its own project).
add_executable(test_annotator_loop test_annotator_loop.cpp)
target_link_libraries(test_annotator_loop PRIVATE dynalabel_ui dynalabel_test_support Qt6::Test)
dynalabel_set_warnings(test_annotator_loop)
add_test(NAME annotator_loop COMMAND test_annotator_loop)
set_tests_properties(annotator_loop PROPERTIES LABELS ui TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;DYNALABEL_TEST_ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts")
