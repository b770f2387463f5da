# Tests: labels lib, cli, gui, fuzz, install, docs. Benchmarks live in tests/bench (not run by CTest).
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(lib)
add_subdirectory(cli)
add_subdirectory(exercise)
add_subdirectory(lesson)
add_subdirectory(install)
add_subdirectory(docs)
if(ROTLAB_BUILD_GUI)
  if(ROTLAB_SANITIZE)
    add_subdirectory(sanitizer)  # rotlab_sanitizer_gui_environment() for the GUI tests
  endif()
  add_subdirectory(gui)
endif()
# Fuzz targets: libFuzzer with ROTLAB_BUILD_FUZZ (clang), else a replay of their corpus.
add_subdirectory(fuzz)
if(ROTLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
