# One object per source here (no unity batches, top CMakeLists.txt): the test files keep
# file-local helpers of the same names.
set(CMAKE_UNITY_BUILD OFF)
if(NOT TARGET rotlab::lesson)
  return()  # the lesson library needs the exercise engine
endif()
# Tests of the lessons.
#  - rotlab_lesson_tests      parser, Markdown/TeX typesetting, the shipped lesson (label lib)
#  - rotlab_lesson_cli_tests  `rotlab lesson ...` run as the real program (label cli)
add_executable(rotlab_lesson_tests
  test_parser.cpp
  test_markup.cpp
  test_shipped.cpp
  test_lesson_content.cpp
)
target_link_libraries(rotlab_lesson_tests PRIVATE rotlab::lesson rotlab::exercise_io GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_lesson_tests PRIVATE
  ROTLAB_LESSON_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROTLAB_LESSON_EXAMPLES="${PROJECT_SOURCE_DIR}/examples/exercises")
gtest_discover_tests(rotlab_lesson_tests PROPERTIES LABELS lib TIMEOUT 120 DISCOVERY_TIMEOUT 60)

find_package(nlohmann_json REQUIRED)
add_executable(rotlab_lesson_cli_tests test_cli.cpp)
target_link_libraries(rotlab_lesson_cli_tests PRIVATE rotlab_test_run_rotlab GTest::gtest_main nlohmann_json::nlohmann_json rotlab_warnings)
target_compile_definitions(rotlab_lesson_cli_tests PRIVATE ROTLAB_LESSON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rotlab_lesson_cli_tests PROPERTIES LABELS cli TIMEOUT 120 DISCOVERY_TIMEOUT 60)
