# CLI tests (label cli): the built rotlab executable is run through a small GoogleTest harness
# (posix_spawn), and its output checked against computations made inside the tests.
find_package(nlohmann_json REQUIRED)

# run_rotlab: spawning the built rotlab and reading its output, for every CLI test program.
add_library(rotlab_test_run_rotlab STATIC run_rotlab.cpp)
target_include_directories(rotlab_test_run_rotlab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotlab_test_run_rotlab PUBLIC GTest::gtest PRIVATE rotlab_warnings)
target_compile_definitions(rotlab_test_run_rotlab PUBLIC
  ROTLAB_EXE="$<TARGET_FILE:rotlab>" ROTLAB_VERSION="${PROJECT_VERSION}")
add_dependencies(rotlab_test_run_rotlab rotlab)

add_executable(rotlab_cli_tests
  convert_test.cpp
  batch_test.cpp
  batch_threads_test.cpp
  commands_test.cpp
)
target_link_libraries(rotlab_cli_tests PRIVATE rotlab_test_run_rotlab GTest::gtest_main nlohmann_json::nlohmann_json rotlab_warnings)
rotlab_precompile_headers(rotlab_cli_tests ${ROTLAB_PCH_STD} ${ROTLAB_PCH_GTEST} <nlohmann/json.hpp>)
gtest_discover_tests(rotlab_cli_tests
  PROPERTIES LABELS cli TIMEOUT 120
  DISCOVERY_TIMEOUT 60)

# Writes that fail (file size limit, full or read-only tmpfs, missing folder): see the file.
add_executable(rotlab_write_failure_tests write_failure_test.cpp)
target_link_libraries(rotlab_write_failure_tests PRIVATE rotlab_test_run_rotlab GTest::gtest_main nlohmann_json::nlohmann_json rotlab_warnings)
target_compile_definitions(rotlab_write_failure_tests PRIVATE ROTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rotlab_write_failure_tests PROPERTIES LABELS cli TIMEOUT 120 DISCOVERY_TIMEOUT 60)
