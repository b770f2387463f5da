# Tests: labels lib, cli, gui, serve, fuzz, install, docs, browser. Benchmarks live in tests/bench (not run by CTest).
find_package(GTest REQUIRED)
include(GoogleTest)

# rotlab_gtest_group(NAME COMMAND...): one CTest entry for a group of GoogleTest tests (one
# program, usually with --gtest_filter; COMMAND may start with a launcher such as xvfb-run),
# run through scripts/gtest-group.sh: a failing test fails the entry, a filter that selects no
# test fails it, and a GTEST_SKIP in a group that otherwise passed shows the entry as skipped.
function(rotlab_gtest_group name)
  add_test(NAME ${name} COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/gtest-group.sh ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()

add_subdirectory(lib)
add_subdirectory(cli)
add_subdirectory(tools)
add_subdirectory(exercise)
add_subdirectory(lesson)
if(NOT ROTLAB_SANITIZE)  # the sanitizer builds do not run these (CMakePresets.json's filters)
  add_subdirectory(install)
  add_subdirectory(docs)
endif()
add_subdirectory(browser)  # rotlab serve's pages in headless Chromium
if(ROTLAB_BUILD_GUI)
  if(ROTLAB_SANITIZE)
    add_subdirectory(sanitizer)  # rotlab_sanitizer_gui_environment() for the GUI tests
  endif()
  add_subdirectory(gui)
endif()
# Fuzz targets: libFuzzer with ROTLAB_BUILD_FUZZ (clang), else a replay of their corpus.
add_subdirectory(serve)  # label serve: the classroom server
add_subdirectory(fuzz)
if(ROTLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
