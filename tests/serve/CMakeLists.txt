# rotlab serve tests (label serve): a real `rotlab serve` on a free port per test (started with
# posix_spawn, stopped with SIGTERM, its exit status checked), requests with cpp-httplib's
# client, expectations computed with rotlab::exercise from the exercise file.
# serve_process.cpp/hpp (start, read the URLs, stop) and contract_client.cpp/hpp (JSON
# requests) are shared by every test program here.
if(NOT TARGET rotlab_serve)
  return()
endif()

find_package(nlohmann_json REQUIRED)
add_library(rotlab_serve_test_support STATIC serve_process.cpp contract_client.cpp)
target_include_directories(rotlab_serve_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotlab_serve_test_support PUBLIC rotlab::exercise_io PkgConfig::HTTPLIB nlohmann_json::nlohmann_json PRIVATE rotlab_warnings)
target_compile_definitions(rotlab_serve_test_support PUBLIC
  ROTLAB_EXE="$<TARGET_FILE:rotlab>" ROTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rotlab_serve_test_support rotlab)

add_executable(rotlab_serve_contract_tests contract_test.cpp contract_teacher_test.cpp)
target_link_libraries(rotlab_serve_contract_tests PRIVATE rotlab_serve_test_support GTest::gtest_main rotlab_warnings)
gtest_discover_tests(rotlab_serve_contract_tests PROPERTIES LABELS serve TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# Hostile input and failures (robust_*), and the load benchmark: a raw-socket HTTP/1.1 client
# (exact bytes, no normalisation of paths), the answers made from an exercise file's key, and
# the server process's peak RSS and CPU time.
add_library(rotlab_serve_robust_support STATIC robust_support.cpp)
target_link_libraries(rotlab_serve_robust_support PUBLIC rotlab_serve_test_support PRIVATE rotlab_warnings)

# Malformed HTTP, huge headers, slow clients, bodies, rates, paths, tokens, the key: one server
# for the whole program (~20 s).
add_executable(rotlab_serve_robust_tests robust_http_test.cpp robust_access_test.cpp)
target_link_libraries(rotlab_serve_robust_tests PRIVATE rotlab_serve_robust_support GTest::gtest_main rotlab_warnings)
add_test(NAME serve_robust COMMAND rotlab_serve_robust_tests)
set_tests_properties(serve_robust PROPERTIES LABELS serve TIMEOUT 90)

# kill -9 during a class answering, restart on the same --db; SIGTERM exits 0, the db is whole.
add_executable(rotlab_serve_kill_tests robust_kill_test.cpp)
target_link_libraries(rotlab_serve_kill_tests PRIVATE rotlab_serve_robust_support GTest::gtest_main rotlab_warnings)
add_test(NAME serve_kill9 COMMAND rotlab_serve_kill_tests)
set_tests_properties(serve_kill9 PROPERTIES LABELS serve TIMEOUT 90)

# The load benchmark (not a test; its smoke run, label bench, keeps it from rotting).
if(ROTLAB_BUILD_BENCH)
  add_executable(rotlab_serve_bench serve_bench.cpp)
  target_link_libraries(rotlab_serve_bench PRIVATE rotlab_serve_robust_support rotlab_warnings)
  add_test(NAME serve_bench_smoke COMMAND rotlab_serve_bench --students=12 --answers=5)
  set_tests_properties(serve_bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()
