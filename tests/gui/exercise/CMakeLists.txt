# Exercise panel tests (label gui): the panel on a RotationModel, without panes (no VTK
# drawing), so they are quick. Run under xvfb-run when there is no display, as tests/gui does.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(test_gui_exercise exercise_panel_test.cpp exercise_text_test.cpp)
target_link_libraries(test_gui_exercise PRIVATE rotlab::ui rotlab::exercise_io Qt6::Test GTest::gtest rotlab_warnings)
target_compile_definitions(test_gui_exercise PRIVATE ROTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/exercises")
rotlab_next_launcher()  # tests/gui's: this test's own display start number
rotlab_gtest_group(gui_exercise ${ROTLAB_GUI_TEST_LAUNCHER} $<TARGET_FILE:test_gui_exercise>)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime)
file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
set_tests_properties(gui_exercise PROPERTIES LABELS gui TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime")

# A look at the panel in the whole window (not a test):
#   xvfb-run -a -s "-screen 0 1600x1000x24" tests/gui/exercise/exercise_screenshot out.png
add_executable(exercise_screenshot screenshot_main.cpp)
target_link_libraries(exercise_screenshot PRIVATE rotlab::ui Qt6::Test rotlab_warnings)

if(COMMAND rotlab_sanitizer_gui_environment)  # sanitizer builds: tests/sanitizer
  rotlab_sanitizer_gui_environment()
endif()
