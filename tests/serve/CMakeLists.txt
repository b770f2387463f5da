# `rotlab serve` from outside (label serve): a real server on a free port (--port 0), started
# and stopped by each test program.
find_package(nlohmann_json REQUIRED)

# The server as a child process, a raw-socket HTTP/1.1 client and the answers made from an
# exercise file's key (shared by the robustness tests, the kill -9 test and the benchmark).
add_library(rotlab_serve_robust_support STATIC robust_support.cpp)
target_link_libraries(rotlab_serve_robust_support PUBLIC rotlab::exercise_io nlohmann_json::nlohmann_json PRIVATE rotlab_warnings)

# Hostile input: malformed HTTP, huge headers, slow clients, bodies, rates, paths, tokens, the key.
add_executable(rotlab_serve_robust_tests robust_http_test.cpp robust_access_test.cpp)
target_link_libraries(rotlab_serve_robust_tests PRIVATE rotlab_serve_robust_support GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_serve_robust_tests PRIVATE
  ROTLAB_EXE="$<TARGET_FILE:rotlab>" ROTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rotlab_serve_robust_tests rotlab)
add_test(NAME serve_robust COMMAND rotlab_serve_robust_tests)
set_tests_properties(serve_robust PROPERTIES LABELS serve TIMEOUT 90)

# kill -9 during a load, restart on the same --db; SIGTERM exits 0 and leaves the db whole.
add_executable(rotlab_serve_kill_tests robust_kill_test.cpp)
target_link_libraries(rotlab_serve_kill_tests PRIVATE rotlab_serve_robust_support GTest::gtest_main rotlab_warnings)
target_compile_definitions(rotlab_serve_kill_tests PRIVATE
  ROTLAB_EXE="$<TARGET_FILE:rotlab>" ROTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rotlab_serve_kill_tests rotlab)
add_test(NAME serve_kill9 COMMAND rotlab_serve_kill_tests)
set_tests_properties(serve_kill9 PROPERTIES LABELS serve TIMEOUT 90)

# The load benchmark (not a test; its smoke run, label bench, keeps it from rotting).
if(ROTLAB_BUILD_BENCH)
  add_executable(rotlab_serve_bench serve_bench.cpp)
  target_link_libraries(rotlab_serve_bench PRIVATE rotlab_serve_robust_support rotlab_warnings)
  target_compile_definitions(rotlab_serve_bench PRIVATE
    ROTLAB_CLI_PATH="$<TARGET_FILE:rotlab>" ROTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(rotlab_serve_bench rotlab)
  add_test(NAME serve_bench_smoke COMMAND rotlab_serve_bench --students=12 --answers=5)
  set_tests_properties(serve_bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()
