# Tests: labels lib, cli, gui. Benchmarks live in tests/bench (not run by CTest).
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(lib)
add_subdirectory(cli)
if(ROTLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()
if(ROTLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
