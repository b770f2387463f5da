# CLI tests (label cli): the built rotlab executable is run through a small GoogleTest harness
# (posix_spawn), and its output checked against computations made inside the tests.
find_package(nlohmann_json REQUIRED)

add_executable(rotlab_cli_tests
  run_rotlab.cpp
  convert_test.cpp
  batch_test.cpp
  batch_threads_test.cpp
  commands_test.cpp
)
target_link_libraries(rotlab_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json rotlab_warnings)
rotlab_precompile_headers(rotlab_cli_tests ${ROTLAB_PCH_STD} ${ROTLAB_PCH_GTEST} <nlohmann/json.hpp>)
target_compile_definitions(rotlab_cli_tests PRIVATE
  ROTLAB_EXE="$<TARGET_FILE:rotlab>"
  ROTLAB_VERSION="${PROJECT_VERSION}")
add_dependencies(rotlab_cli_tests rotlab)
gtest_discover_tests(rotlab_cli_tests
  PROPERTIES LABELS cli TIMEOUT 120
  DISCOVERY_TIMEOUT 60)

# Writes that fail (file size limit, full or read-only tmpfs, missing folder): see the file.
add_executable(rotlab_write_failure_tests run_rotlab.cpp write_failure_test.cpp)
target_link_libraries(rotlab_write_failure_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json rotlab_warnings)
target_compile_definitions(rotlab_write_failure_tests PRIVATE
  ROTLAB_EXE="$<TARGET_FILE:rotlab>" ROTLAB_VERSION="${PROJECT_VERSION}" ROTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rotlab_write_failure_tests rotlab)
gtest_discover_tests(rotlab_write_failure_tests PROPERTIES LABELS cli TIMEOUT 120 DISCOVERY_TIMEOUT 60)
