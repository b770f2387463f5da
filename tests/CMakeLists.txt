# Tests: labels lib, cli, gui, fuzz. Benchmarks live in tests/bench (not run by CTest).
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(lib)
add_subdirectory(cli)
add_subdirectory(tools)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/exercise/CMakeLists.txt)
  add_subdirectory(exercise)
endif()
# Issue 5/6 suites, picked up once their owners commit them.
foreach(suite lesson install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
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
