# rotlab: the command line. Links the rotation library only (no Qt, no VTK); it does argument
# handling and formatting, every piece of rotation math comes from rotlab::core.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(rotlab
  main.cpp
  app.cpp
  input.cpp
  output.cpp
  convert.cpp
  batch.cpp
  batch_pipeline.cpp
  slerp.cpp
  align.cpp
  compose.cpp
  random.cpp
  handover.cpp
  identify.cpp
)
# app/common: what rotlab shares with rotlab-gui (usage_error.hpp).
target_include_directories(rotlab PRIVATE ${PROJECT_SOURCE_DIR}/app/common)
find_package(Threads REQUIRED)
target_link_libraries(rotlab PRIVATE Threads::Threads rotlab::core rotlab::tools CLI11::CLI11 nlohmann_json::nlohmann_json rotlab_warnings)
target_compile_definitions(rotlab PRIVATE ROTLAB_VERSION="${PROJECT_VERSION}")
rotlab_precompile_headers(rotlab ${ROTLAB_PCH_STD} <CLI/CLI.hpp> <nlohmann/json.hpp>)
# The exercise commands (exercise new|solve|sheet, check, grade), written by the
# exercise engine's side on top of rotlab::exercise_io.
if(TARGET rotlab::exercise_io)
  target_sources(rotlab PRIVATE exercise/exercise_commands.cpp)
  target_link_libraries(rotlab PRIVATE rotlab::exercise_io)
  target_compile_definitions(rotlab PRIVATE ROTLAB_WITH_EXERCISES=1)
endif()
# The lesson commands (lesson check|list|export), on rotlab::lesson.
if(TARGET rotlab::lesson)
  target_sources(rotlab PRIVATE lesson_commands.cpp)
  target_link_libraries(rotlab PRIVATE rotlab::lesson)
  target_compile_definitions(rotlab PRIVATE ROTLAB_WITH_LESSONS=1)
endif()
# rotlab serve hands over to rotlab-serve (app/serve), built when its libraries are there.
if(TARGET rotlab-serve)
  target_compile_definitions(rotlab PRIVATE ROTLAB_WITH_SERVE=1)
  add_dependencies(rotlab rotlab-serve)  # `rotlab serve` works once rotlab is built
endif()
# rotlab-gui and rotlab-serve are placed in the same folder: `rotlab gui` / `rotlab render` /
# `rotlab serve` look for them there.
set_target_properties(rotlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS rotlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
