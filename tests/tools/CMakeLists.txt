# Tests of the tool conventions (label lib): snippets read back by each tool's documented
# semantics, written independently with Eigen, and the convention detective.
find_package(Eigen3 REQUIRED NO_MODULE)
add_executable(rotlab_tools_tests test_snippets.cpp test_identify.cpp)
target_link_libraries(rotlab_tools_tests PRIVATE rotlab::tools GTest::gtest_main Eigen3::Eigen rotlab_warnings)
gtest_discover_tests(rotlab_tools_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS lib TIMEOUT 120)

# The snippets run in the real tools (label cli): SciPy (Debian's python3-scipy, so Debian's
# python3), Eigen and GLM compiled with the C++ compiler, three.js under node with `three`
# installed from the npm registry into the build folder. Exit 77 = skipped, with the reason.
find_program(ROTLAB_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ROTLAB_SYSTEM_PYTHON)
  find_program(ROTLAB_SYSTEM_PYTHON NAMES python3 REQUIRED)
endif()
foreach(tool scipy eigen glm threejs)
  add_test(NAME tools.snippets.${tool}
           COMMAND ${ROTLAB_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_snippets.py $<TARGET_FILE:rotlab> ${tool}
                   ${CMAKE_CURRENT_BINARY_DIR}/snippets)
  set_tests_properties(tools.snippets.${tool} PROPERTIES LABELS cli TIMEOUT 600 SKIP_RETURN_CODE 77
                       RESOURCE_LOCK snippets_dir)
endforeach()

# The CLI of the tools (label cli): convert --to code:..., --frame, identify.
find_package(nlohmann_json REQUIRED)
add_executable(rotlab_tools_cli_tests cli_tools_test.cpp)
target_link_libraries(rotlab_tools_cli_tests PRIVATE rotlab_test_run_rotlab GTest::gtest_main nlohmann_json::nlohmann_json Eigen3::Eigen rotlab_warnings)
gtest_discover_tests(rotlab_tools_cli_tests PROPERTIES LABELS cli TIMEOUT 120 DISCOVERY_TIMEOUT 60)
