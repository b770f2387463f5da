# Documentation tests (label docs): docs/equations.md against the lesson that cites the lecture's
# equations and against the sources that implement and test them.
add_executable(rotlab_docs_tests test_equations_table.cpp)
target_link_libraries(rotlab_docs_tests PRIVATE GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_docs_tests PRIVATE ROTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rotlab_docs_tests TEST_PREFIX docs. PROPERTIES LABELS docs TIMEOUT 60 DISCOVERY_TIMEOUT 60)
