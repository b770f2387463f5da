# rotlab_serve: the classroom server behind `rotlab serve` (cpp-httplib, SQLite, OpenSSL),
# with the pages of web/ compiled in. rotlab_serve_text is its request parsing alone (plain
# C++ on nlohmann_json), for the fuzz target.
find_package(nlohmann_json REQUIRED)
# The request parsing needs nothing else, so its fuzz target builds whatever is installed.
add_library(rotlab_serve_text STATIC request_text.cpp tokens.cpp)
target_include_directories(rotlab_serve_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotlab_serve_text PUBLIC rotlab::core PRIVATE nlohmann_json::nlohmann_json rotlab_warnings)
target_compile_options(rotlab_serve_text PRIVATE ${ROTLAB_FUZZ_COVERAGE})  # it is fuzzed

find_package(PkgConfig REQUIRED)
find_package(SQLite3)
find_package(OpenSSL COMPONENTS Crypto)
# Debian's libcpp-httplib-dev is the compiled library (libcpp-httplib.so, built with OpenSSL,
# zlib and Brotli); its pkg-config file gives the matching CPPHTTPLIB_*_SUPPORT definitions.
pkg_check_modules(HTTPLIB IMPORTED_TARGET GLOBAL cpp-httplib)  # GLOBAL: tests/serve use it too
if(NOT HTTPLIB_FOUND OR NOT SQLite3_FOUND OR NOT OpenSSL_FOUND OR NOT TARGET rotlab::exercise_io)
  message(STATUS "rotlab serve is not built: it needs libcpp-httplib-dev, libsqlite3-dev and libssl-dev")
  return()
endif()

# web/ as a generated table; the glob is re-checked at every build, so new files are picked up.
set(web_root ${PROJECT_SOURCE_DIR}/web)
file(GLOB_RECURSE web_files CONFIGURE_DEPENDS ${web_root}/*)
set(web_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_web_files.cpp)
add_custom_command(OUTPUT ${web_cpp}
  COMMAND ${CMAKE_COMMAND} -DROOT=${web_root} -DOUT=${web_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  COMMENT "Embedding web/ into rotlab serve")

add_library(rotlab_serve STATIC store.cpp classroom.cpp routes.cpp connection.cpp server.cpp static_files.cpp ${web_cpp})
target_include_directories(rotlab_serve PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotlab_serve
  PUBLIC rotlab_serve_text rotlab::exercise_io nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::HTTPLIB SQLite::SQLite3 OpenSSL::Crypto rotlab_warnings)

# rotlab-serve: `rotlab serve` (rotlab hands the command over to it, so rotlab itself links
# none of cpp-httplib, SQLite and OpenSSL, and starts in a few ms).
find_package(CLI11 REQUIRED)
add_executable(rotlab-serve serve_main.cpp)
target_include_directories(rotlab-serve PRIVATE ${PROJECT_SOURCE_DIR}/app/common)
target_link_libraries(rotlab-serve PRIVATE rotlab_serve CLI11::CLI11 rotlab_warnings)
set_target_properties(rotlab-serve PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS rotlab-serve RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
