# GUI tests (label gui). They need an X display: when none is set at configure time (CI, a
# headless machine) each test runs under its own `xvfb-run -a`. Total time is kept well under
# three minutes on two cores with Mesa's software renderer.
add_compile_options(${ROTLAB_GUI_SANITIZER_OPTIONS})  # -O0 under the sanitizers (top CMakeLists.txt)
find_program(XVFB_RUN xvfb-run)
# `xvfb-run -a` takes the first free display from its start number on; tests that start at the
# same moment (ctest -j) could race for one number, so every test starts from its own (-n),
# also across the subdirectories: the next number is a global property, and each test calls
# rotlab_next_launcher() for its ROTLAB_GUI_TEST_LAUNCHER.
set_property(GLOBAL PROPERTY ROTLAB_GUI_DISPLAY 120)
macro(rotlab_next_launcher)
  get_property(rotlab_display GLOBAL PROPERTY ROTLAB_GUI_DISPLAY)
  set(ROTLAB_GUI_TEST_LAUNCHER "")
  if("$ENV{DISPLAY}" STREQUAL "" AND XVFB_RUN)
    # Xvfb's own messages (a crash, a refused client) go to a log that gtest-group.sh shows
    # when the test fails. -noreset: Xvfb would otherwise reset when its last client leaves,
    # and a test that opens its next X connection during that reset fails to connect (the
    # scene tests open and close one per render window).
    file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/Testing/xvfb)
    set(ROTLAB_GUI_TEST_LAUNCHER ${XVFB_RUN} -a -n ${rotlab_display} -e ${CMAKE_BINARY_DIR}/Testing/xvfb/display-${rotlab_display}.log
        -s "-screen 0 1600x1200x24 -noreset")
  endif()
  math(EXPR rotlab_display "${rotlab_display} + 3")
  set_property(GLOBAL PROPERTY ROTLAB_GUI_DISPLAY ${rotlab_display})
endmacro()

# --- widget, model and export tests (one executable, run in groups) ------------------------
add_executable(test_gui_app
  gui_test_main.cpp
  model_test.cpp
  keyframe_file_test.cpp
  editors_test.cpp
  conventions_panel_test.cpp
  window_test.cpp
  export_test.cpp
  command_line_test.cpp
  undo_test.cpp
  manipulation_test.cpp
  manipulation_gimbal_sphere_test.cpp
  orient_exercise_test.cpp
  layout_fit_test.cpp
  image_compare_test.cpp
  vector_figure_test.cpp
  vector_depth_order_test.cpp)
target_link_libraries(test_gui_app PRIVATE rotlab::ui rotlab::ui_internals GTest::gtest rotlab_warnings)
find_package(Qt6 REQUIRED COMPONENTS Test)  # the undo and manipulation tests drive the widgets with QTest
target_link_libraries(test_gui_app PRIVATE Qt6::Test)
rotlab_precompile_headers(test_gui_app ${ROTLAB_PCH_STD} ${ROTLAB_PCH_QT} ${ROTLAB_PCH_GTEST} <QTest>)
target_compile_definitions(test_gui_app PRIVATE
  ROTLAB_GUI_EXE="$<TARGET_FILE:rotlab-gui>"
  ROTLAB_GUI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(test_gui_app rotlab-gui)

macro(rotlab_gui_test name filter timeout_s)
  rotlab_next_launcher()
  rotlab_gtest_group(${name} ${ROTLAB_GUI_TEST_LAUNCHER} $<TARGET_FILE:test_gui_app> --gtest_filter=${filter})
  set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT ${timeout_s}
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime")
endmacro()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime)
# Timeouts only bound a hang: a loaded 2-core machine or a sanitizer build runs these several
# times more slowly than an idle one, and no test checks wall-clock time.
rotlab_gui_test(gui_model "Model*:KeyframeFile*" 600)
rotlab_gui_test(gui_editors "Editors*" 600)
rotlab_gui_test(gui_window "Window*" 600)
rotlab_gui_test(gui_export "Export*" 600)
rotlab_gui_test(gui_command_line "CommandLine*" 600)
rotlab_gui_test(gui_undo "Undo*" 600)
rotlab_gui_test(gui_manipulation "ManipulationTest*" 600)
rotlab_gui_test(gui_manipulation_gs "ManipulationGimbalSphere*" 600)
rotlab_gui_test(gui_layout_fit "LayoutFit*" 600)
rotlab_gui_test(gui_image_compare "ImageCompare*" 600)
rotlab_gui_test(gui_orient_exercise "OrientExercise*" 600)
rotlab_gui_test(gui_vector_figure "VectorFigure*" 600)
set_tests_properties(gui_layout_fit PROPERTIES COST 50)  # seconds: longest first (tests/gui/lesson)
set_tests_properties(gui_window PROPERTIES COST 40)

# --- `rotlab-gui --render` against reviewed reference images -------------------------------
# Each test renders one pane into the build folder (render_<name>.png) and compares it with
# tests/gui/references/<name>.png: at most 1 % of the pixels may differ by more than 40 (of 255)
# in a channel (see ui/src/image_compare.hpp). A thin feature can vanish within that 1 %, so
# each test also names the features it needs by colour (--expect-color R,G,B:MIN_PIXELS, the
# colours of ui/include/rotlab/ui/scene.hpp); MIN_PIXELS is above what the feature's caption
# or legend alone draws in that colour, so the feature itself must be there.
# A missing reference fails the test and is never written into the source tree: the message
# names the render in the build folder; look at it, and if it is right copy it to
# tests/gui/references/<name>.png and commit it.
macro(rotlab_render_test name)
  rotlab_next_launcher()
  add_test(NAME gui_render_${name}
    COMMAND ${ROTLAB_GUI_TEST_LAUNCHER} $<TARGET_FILE:rotlab-gui> --render ${ARGN} --size 480x360
            --out ${CMAKE_CURRENT_BINARY_DIR}/render_${name}.png
            --reference ${CMAKE_CURRENT_SOURCE_DIR}/references/${name}.png)
  set_tests_properties(gui_render_${name} PROPERTIES LABELS gui TIMEOUT 300)
endmacro()
# The features: the y axes (world and body, green; their labels draw ~110 of their ~420
# pixels); the orange highlight of the two aligned rings; the magenta axis r (its two captions
# draw ~330 of its ~1250 pixels); the five method traces on the sphere and on S^3 (their legend
# lines draw 100-700 pixels each); in the grid the small axis pane's r (captions ~190 of ~390).
set(ROTLAB_WORLD_Y_RGB 64,230,77)  # kWorldYRgb (the body y' has the same hue)
set(ROTLAB_GIMBAL_LOCK_RGB 255,128,0)
set(ROTLAB_AXIS_RGB 220,0,220)
rotlab_render_test(aircraft --pane aircraft --rotation "euler ZYX 30,20,10" --expect-color ${ROTLAB_WORLD_Y_RGB}:250)
rotlab_render_test(gimbal_lock --pane gimbal --rotation "euler ZYX 30,90,20" --expect-color ${ROTLAB_GIMBAL_LOCK_RGB}:4000)
rotlab_render_test(gimbal_free --pane gimbal --rotation "euler ZXZ 40,50,30")
rotlab_render_test(axis --pane axis --rotation "axis-angle 1,1,1 80" --expect-color ${ROTLAB_AXIS_RGB}:700)
rotlab_render_test(sphere --pane sphere --keyframes ${CMAKE_CURRENT_SOURCE_DIR}/data/demo_keyframes.json --u 1.5
  --expect-color 242,38,38:500      # slerp (methodColor in ui/src/scenes/scene.cpp, 8-bit)
  --expect-color 38,217,242:450     # nlerp
  --expect-color 64,217,51:700      # Euler-angle lerp
  --expect-color 250,217,25:1100    # matrix lerp (two legend lines)
  --expect-color 153,89,255:600)    # SQUAD
rotlab_render_test(all --pane all --rotation "axis-angle 1,2,3 60" --expect-color ${ROTLAB_AXIS_RGB}:280)

# The subdirectories (added only from here) call rotlab_next_launcher() for each test too.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/CMakeLists.txt)
  add_subdirectory(scenes)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/exercise/CMakeLists.txt)
  add_subdirectory(exercise)
  foreach(target test_gui_exercise exercise_screenshot)  # they test ui/src's exercise panel
    if(TARGET ${target})
      target_link_libraries(${target} PRIVATE rotlab::ui_internals)
    endif()
  endforeach()
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/session/CMakeLists.txt)
  add_subdirectory(session)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lesson/CMakeLists.txt)
  add_subdirectory(lesson)
endif()

if(COMMAND rotlab_sanitizer_gui_environment)  # sanitizer builds: tests/sanitizer
  rotlab_sanitizer_gui_environment()
endif()
