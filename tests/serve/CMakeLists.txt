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
