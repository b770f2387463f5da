# One object per source here (no unity batches, top CMakeLists.txt): the test files keep
# file-local helpers of the same names.
set(CMAKE_UNITY_BUILD OFF)
# Tests of the exercise engine.
#  - rotlab_exercise_tests          engine tests (label lib): solvers against independent
#                                   computations, every correct form accepted, every diagnosis
#                                   triggered by a real wrong answer, every kind through
#                                   generate -> solve -> check, the generators pinned by value,
#                                   files, grading.
#  - rotlab_exercise_cli_tests      command tests (label cli), run against the real `rotlab`.
#  - rotlab_exercise_bench          Google Benchmark of grading a class (not a CTest test).
set(ROTLAB_EXERCISE_EXAMPLES ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/exercises)

add_executable(rotlab_exercise_tests
  test_solvers.cpp
  test_checker.cpp
  test_files.cpp
  test_every_kind.cpp
  test_pinned.cpp
  test_practice.cpp
  test_worked_solutions.cpp
  test_personal.cpp
  test_orient.cpp
  test_key_sign.cpp
)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(rotlab_exercise_tests PRIVATE rotlab::exercise_io nlohmann_json::nlohmann_json GTest::gtest_main Eigen3::Eigen rotlab_warnings)
rotlab_precompile_headers(rotlab_exercise_tests ${ROTLAB_PCH_STD} ${ROTLAB_PCH_GTEST} <nlohmann/json.hpp>)
target_compile_definitions(rotlab_exercise_tests PRIVATE ROTLAB_EXERCISE_EXAMPLES="${ROTLAB_EXERCISE_EXAMPLES}")
gtest_discover_tests(rotlab_exercise_tests PROPERTIES LABELS lib TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# The CLI tests run the real `rotlab` (app/cli wires the exercise commands into it).
set(ROTLAB_EXERCISE_CLI_TARGET rotlab)
add_executable(rotlab_exercise_cli_tests test_cli.cpp test_cli_personal.cpp test_cli_orient.cpp)
target_link_libraries(rotlab_exercise_cli_tests PRIVATE rotlab::exercise_io GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_exercise_cli_tests PRIVATE
  ROTLAB_EXERCISE_CLI="$<TARGET_FILE:${ROTLAB_EXERCISE_CLI_TARGET}>"
  ROTLAB_EXERCISE_EXAMPLES="${ROTLAB_EXERCISE_EXAMPLES}")
add_dependencies(rotlab_exercise_cli_tests ${ROTLAB_EXERCISE_CLI_TARGET})
gtest_discover_tests(rotlab_exercise_cli_tests PROPERTIES LABELS cli TIMEOUT 120 DISCOVERY_TIMEOUT 60)

if(ROTLAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(rotlab_exercise_bench bench_grading.cpp)
  target_link_libraries(rotlab_exercise_bench PRIVATE rotlab::exercise benchmark::benchmark rotlab_warnings)
endif()
