# One object per source here (no unity batches, top CMakeLists.txt): the test files keep
# file-local helpers of the same names.
set(CMAKE_UNITY_BUILD OFF)
# Classroom mode tests (label gui): the lesson in the window (state, keys, Escape,
# every step of the shipped lecture renders) and rotlab-gui's --lesson / --export-lesson
# command line. Each group runs under its own `xvfb-run -a` when there is no display.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(test_gui_lesson
  ../gui_test_main.cpp
  lesson_window_test.cpp
  lesson_layout_test.cpp
  presenter_test.cpp
  lesson_command_line_test.cpp
  lesson_handout_test.cpp
  answer_hiding_test.cpp
  camera_step_test.cpp)
target_include_directories(test_gui_lesson PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_gui_lesson PRIVATE rotlab::ui rotlab::ui_internals rotlab::lesson Qt6::Test GTest::gtest rotlab_warnings)
rotlab_precompile_headers(test_gui_lesson ${ROTLAB_PCH_STD} ${ROTLAB_PCH_QT} ${ROTLAB_PCH_GTEST} <QTest>)
target_compile_definitions(test_gui_lesson PRIVATE
  ROTLAB_GUI_EXE="$<TARGET_FILE:rotlab-gui>"
  ROTLAB_LESSON_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ROTLAB_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_gui_lesson rotlab-gui)
if(TARGET rotlab)
  target_compile_definitions(test_gui_lesson PRIVATE ROTLAB_CLI_EXE="$<TARGET_FILE:rotlab>")
  add_dependencies(test_gui_lesson rotlab)
endif()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime)
file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
# `screen`: the Xvfb screen(s) (the layout tests need a 1920x1080 window).
macro(rotlab_lesson_test_on name filter timeout_s screen)
  rotlab_next_launcher()  # this test's own display start number
  string(REPLACE "-screen 0 1600x1200x24" "${screen}" lesson_launcher "${ROTLAB_GUI_TEST_LAUNCHER}")
  rotlab_gtest_group(${name} ${lesson_launcher} $<TARGET_FILE:test_gui_lesson> --gtest_filter=${filter})
  set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT ${timeout_s}
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime")
endmacro()
macro(rotlab_lesson_test name filter timeout_s)
  rotlab_lesson_test_on(${name} ${filter} ${timeout_s} "-screen 0 1600x1200x24")
endmacro()
rotlab_lesson_test(gui_lesson_window "LessonWindowTest.*:LessonViewTest.*:-LessonWindowTest.EveryStepOfTheShippedLectureRenders" 600)
rotlab_lesson_test(gui_lesson_render "LessonWindowTest.EveryStepOfTheShippedLectureRenders" 600)
rotlab_lesson_test_on(gui_lesson_layout "LessonLayoutTest.*" 600 "-screen 0 1920x1200x24")
# No exercise step, panel kind or practice exercise shows its key before it is earned; the
# exported steps read back by OCR (tesseract-ocr, scripts/install-deps.sh).
rotlab_lesson_test(gui_lesson_answer_hiding "AnswerHiding*" 600)
rotlab_lesson_test(gui_lesson_camera "LessonCameraScene.*" 300)
# Two X screens (a laptop and a projector) for the presenter view.
rotlab_lesson_test_on(gui_lesson_presenter "PresenterView.*" 600 "-screen 0 1280x800x24 -screen 1 1920x1080x24")
rotlab_lesson_test(gui_lesson_command_line "LessonCommandLine.*:-LessonCommandLine.AnUnwritableFolderIsACleanError" 600)
# Skipped as root (who may write into a read-only folder): its own entry, so the skip shows.
rotlab_lesson_test(gui_lesson_unwritable_folder "LessonCommandLine.AnUnwritableFolderIsACleanError" 300)
# The PDF handout, read back with poppler-utils (pdfinfo, pdftotext, pdfimages; skipped without
# them). The read-only folder (skipped as root) has an entry of its own, and so has the whole
# lecture (about 20 s: it runs beside the others under ctest -j).
rotlab_lesson_test(gui_lesson_handout "LessonHandout.*:-LessonHandout.AFolderThatTakesNoFilesIsRefused:LessonHandout.TheShippedLecture*" 600)
rotlab_lesson_test(gui_lesson_handout_lecture "LessonHandout.TheShippedLecture*" 600)
rotlab_lesson_test(gui_lesson_handout_read_only "LessonHandout.AFolderThatTakesNoFilesIsRefused" 300)
# COST (seconds, roughly as measured): `ctest -j` starts the longest tests first even in a fresh
# build that has no timing history, so that none of them is left running alone at the end.
set_tests_properties(gui_lesson_window gui_lesson_command_line PROPERTIES COST 120)
set_tests_properties(gui_lesson_render gui_lesson_answer_hiding PROPERTIES COST 70)
set_tests_properties(gui_lesson_layout PROPERTIES COST 35)
set_tests_properties(gui_lesson_handout gui_lesson_handout_lecture PROPERTIES COST 25)

if(COMMAND rotlab_sanitizer_gui_environment)  # sanitizer builds: tests/sanitizer
  rotlab_sanitizer_gui_environment()
endif()
