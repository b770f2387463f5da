# No lost work (label gui): the session file, autosave, the unsaved-keyframes prompt,
# a kill -9 loop against the real rotlab-gui, and failing writes (file size limit, a full or
# read-only tmpfs). Run under xvfb-run when there is no display, as tests/gui does.
find_package(nlohmann_json REQUIRED)
add_executable(test_gui_session session_test.cpp kill_test.cpp write_failure_gui_test.cpp lock_test.cpp session_test_main.cpp)
target_link_libraries(test_gui_session PRIVATE rotlab::ui rotlab::ui_internals GTest::gtest nlohmann_json::nlohmann_json rotlab_warnings)
rotlab_precompile_headers(test_gui_session ${ROTLAB_PCH_STD} ${ROTLAB_PCH_QT} ${ROTLAB_PCH_GTEST} <nlohmann/json.hpp>)
target_compile_definitions(test_gui_session PRIVATE
  ROTLAB_GUI_EXE="$<TARGET_FILE:rotlab-gui>"
  ROTLAB_GUI_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/gui/data"
  ROTLAB_LESSONS_DIR="${PROJECT_SOURCE_DIR}/lessons")
add_dependencies(test_gui_session rotlab-gui)

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime)
file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
macro(rotlab_session_test name filter timeout_s)  # each on its own display start number
  rotlab_next_launcher()
  rotlab_gtest_group(${name} ${ROTLAB_GUI_TEST_LAUNCHER} $<TARGET_FILE:test_gui_session> --gtest_filter=${filter})
  set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT ${timeout_s}
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime")
endmacro()
rotlab_session_test(gui_session "SessionFile*:Session.*:UnsavedKeyframes*:SessionLock*:SessionSignals*" 600)
rotlab_session_test(gui_session_write_failure "GuiWriteFailure*" 600)
# The kill loop runs rotlab-gui 30 times. Its timeout only bounds a hang: a loaded machine or
# a sanitizer build starts rotlab-gui several times more slowly.
rotlab_session_test(gui_session_kill "KillDuringAutosave*" 1500)
set_tests_properties(gui_session_kill PROPERTIES COST 70)  # seconds: longest first (tests/gui/lesson)
set_tests_properties(gui_session PROPERTIES COST 40)

if(COMMAND rotlab_sanitizer_gui_environment)  # sanitizer builds: tests/sanitizer
  rotlab_sanitizer_gui_environment()
endif()
