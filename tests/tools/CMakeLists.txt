# Tests of the tool conventions (label lib): snippets read back by each tool's documented
# semantics, written independently with Eigen, and the convention detective.
find_package(Eigen3 REQUIRED NO_MODULE)
add_executable(rotlab_tools_tests test_snippets.cpp test_identify.cpp)
target_link_libraries(rotlab_tools_tests PRIVATE rotlab::tools GTest::gtest_main Eigen3::Eigen rotlab_warnings)
gtest_discover_tests(rotlab_tools_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS lib TIMEOUT 120)
