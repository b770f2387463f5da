# Qt-free support code every layer shares: ASCII/UTF-8 text helpers, HTML (escaping, matrix
# tables), the streaming JSON writer and files (bounded reading, the one atomic writer).
# Standard C++ only; its errors are rotlab::InputError / IoError (lib/include/rotlab/error.hpp,
# header only).
add_library(rotlab_support
  src/text.cpp
  src/html.cpp
  src/files.cpp
  src/json_writer.cpp
  src/shortest_double.cpp
)
add_library(rotlab::support ALIAS rotlab_support)
target_include_directories(rotlab_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(rotlab_support PRIVATE rotlab_warnings)
