cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK CMake config references its MPI target, which needs it.
project(rotlab VERSION 0.1.0 DESCRIPTION "Learn and teach 3D rotations" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROTLAB_BUILD_GUI "Build the Qt6/VTK explorer (ui/ and rotlab-gui)" ON)
option(ROTLAB_BUILD_TESTS "Build the tests" ON)
option(ROTLAB_BUILD_BENCH "Build the benchmarks (tests/bench)" ON)
option(ROTLAB_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(ROTLAB_BUILD_FUZZ "Build the libFuzzer targets (tests/fuzz; needs clang and ROTLAB_SANITIZE)" OFF)

# Warnings for project code only (applied per target through this interface library).
add_library(rotlab_warnings INTERFACE)
target_compile_options(rotlab_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  # GCC 12 at -O3 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105329).
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

if(ROTLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Bounds checks in std::vector/array/string_view operator[] (libstdc++): an out-of-range
  # index aborts with a message instead of reading a neighbour that ASan may not see.
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
  # The GUI's entry points and tests (app/gui, tests/gui) build at -O0 there: they are glue
  # that drives Qt and VTK (not instrumented), and their objects compile about a third quicker.
  # ui/ itself, the library, the CLI and their tests stay at the preset's -O1: scene building
  # runs GLM code, and the numerics and the batch run millions of times under the sanitizer.
  set(ROTLAB_GUI_SANITIZER_OPTIONS -O0)
endif()
if(ROTLAB_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT ROTLAB_SANITIZE)
    message(FATAL_ERROR "ROTLAB_BUILD_FUZZ needs clang++ and ROTLAB_SANITIZE=ON (cmake --preset debug-asan)")
  endif()
  # libFuzzer's coverage feedback (-fsanitize=fuzzer-no-link) goes only into what the fuzz
  # targets run: lib/, the serve request parser and tests/fuzz itself (ROTLAB_FUZZ_COVERAGE).
  set(ROTLAB_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
endif()

find_package(glm REQUIRED)
include(GNUInstallDirs)  # the install layout: cmake/RotlabInstall.cmake, at the end
include(cmake/PrecompiledHeaders.cmake)

add_subdirectory(lib)
# Everything after the library compiles up to 8 sources of a target as one translation unit:
# the heavy headers (CLI11, Qt, VTK, GoogleTest, Eigen's decompositions, httplib) are parsed
# and their templates instantiated and optimized once per batch instead of once per file. The
# library itself stays one object per source, as its benchmarks were measured.
option(ROTLAB_UNITY_BUILD "Compile the sources after lib/ in batches of 8 (quicker full builds)" ON)
set(CMAKE_UNITY_BUILD ${ROTLAB_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
if(ROTLAB_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(ROTLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install rules and the Debian package (CPack).
include(cmake/RotlabInstall.cmake)
