# rotlab-gui: the Qt6/VTK explorer (see ui/), and `--render` for pictures without a window.
add_compile_options(${ROTLAB_GUI_SANITIZER_OPTIONS})  # -O0 under the sanitizers (top CMakeLists.txt)
find_package(CLI11 REQUIRED)
add_executable(rotlab-gui main.cpp gui_options.cpp apply_options.cpp render_mode.cpp lesson_mode.cpp)
target_link_libraries(rotlab-gui PRIVATE rotlab::ui rotlab::ui_internals CLI11::CLI11 rotlab_warnings)
target_include_directories(rotlab-gui PRIVATE ${PROJECT_SOURCE_DIR}/app/common)  # readWholeNumber
target_compile_definitions(rotlab-gui PRIVATE ROTLAB_VERSION="${PROJECT_VERSION}")
rotlab_precompile_headers(rotlab-gui ${ROTLAB_PCH_STD} ${ROTLAB_PCH_QT} <CLI/CLI.hpp>)
# Beside `rotlab`, which hands `rotlab gui` / `rotlab render` over to it.
set_target_properties(rotlab-gui PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS rotlab-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# rotlab-gui-bench: frames per second of each pane and of the whole window while the animation
# plays, and the time to the first frame. Not a test; see its --help.
add_executable(rotlab-gui-bench bench_main.cpp)
find_package(Qt6 REQUIRED COMPONENTS Test)
# Qt Test: its window-level mouse events, which Qt handles as a real mouse's (the drag
# scenario).
target_link_libraries(rotlab-gui-bench PRIVATE rotlab::ui rotlab::ui_internals Qt6::Test rotlab_warnings)
set_target_properties(rotlab-gui-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
