# ui/: the Qt6 widgets and the VTK scenes of the explorer. VTK appears only in .cpp files and
# private headers under src/, and is linked PRIVATE. Debian's VTK Qt module is built for Qt5 and is never linked:
# src/ carries its own Qt6 bridge widget (a native child QWindow + vtkGenericOpenGLRenderWindow).
# One object per source here (no unity batches, top CMakeLists.txt): the panes and
# manipulators keep file-local helpers of the same names, and the PCH parses Qt and VTK once.
set(CMAKE_UNITY_BUILD OFF)
find_package(nlohmann_json REQUIRED)  # keyframe files
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms CommonColor
  FiltersCore FiltersSources FiltersGeneral FiltersModeling
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  InteractionStyle
  IOGeometry IOPLY IOImage IOOggTheora
)
find_package(Freetype REQUIRED)  # the library VTK's texts use (src/scenes/vtk_text_cache.cpp)

# include/rotlab/ui: the public headers (the model, the window, the pane widget, the
# session), free of VTK. src/: everything else; tests and rotlab-gui's own modes reach it
# through rotlab::ui_internals. Headers are listed too, for AUTOMOC.
set(ROTLAB_UI_PUBLIC_HEADERS
  include/rotlab/ui/dock_registry.hpp
  include/rotlab/ui/hidden_answer.hpp
  include/rotlab/ui/main_window.hpp
  include/rotlab/ui/pane_widget.hpp
  include/rotlab/ui/rotation_model.hpp
  include/rotlab/ui/scene.hpp
  include/rotlab/ui/session_file.hpp
  include/rotlab/ui/session_keeper.hpp
  include/rotlab/ui/view_state.hpp)
set(ROTLAB_UI_SOURCES
  src/answer_hiding.cpp src/answer_hiding.hpp
  src/axis_angle_editor.cpp src/axis_angle_editor.hpp
  src/conventions_panel.cpp src/conventions_panel.hpp
  src/default_layout.cpp src/default_layout.hpp
  src/editor_support.cpp src/editor_support.hpp
  src/euler_editor.cpp src/euler_editor.hpp
  src/exercise_panel.cpp src/exercise_panel.hpp
  src/exercise_panel_text.cpp src/exercise_panel_text.hpp
  src/export_dialog.cpp src/export_dialog.hpp
  src/exporter.cpp src/exporter.hpp
  src/help_texts.cpp src/help_texts.hpp
  src/image_compare.cpp src/image_compare.hpp
  src/keyframe_file.cpp src/keyframe_file.hpp
  src/keyframe_panel.cpp src/keyframe_panel.hpp
  src/main_window.cpp
  src/main_window_actions.cpp
  src/manipulation/aircraft_manipulator.cpp src/manipulation/aircraft_manipulator.hpp
  src/manipulation/axis_manipulator.cpp src/manipulation/axis_manipulator.hpp
  src/manipulation/manipulator.cpp src/manipulation/manipulator.hpp
  src/manipulation/pane_camera.cpp src/manipulation/pane_camera.hpp
  src/manipulation/pane_hint.cpp src/manipulation/pane_hint.hpp
  src/manipulation/gimbal_manipulator.cpp src/manipulation/gimbal_manipulator.hpp
  src/manipulation/sphere_manipulator.cpp src/manipulation/sphere_manipulator.hpp
  src/manipulation/turn_arrow.cpp src/manipulation/turn_arrow.hpp
  src/matrix_view.cpp src/matrix_view.hpp
  src/monospace.hpp
  src/model_checks.cpp src/model_checks.hpp
  src/pane_grid.cpp src/pane_grid.hpp
  src/pane_widget.cpp
  src/presets_panel.cpp src/presets_panel.hpp
  src/quaternion_editor.cpp src/quaternion_editor.hpp
  src/refresh_throttle.cpp src/refresh_throttle.hpp
  src/rotation_model.cpp
  src/rotation_model_answer.cpp
  src/staged_animation.cpp src/staged_animation.hpp
  src/scene_render.cpp src/scene_render.hpp
  src/text_input.cpp src/text_input.hpp
  src/vtk_opengl_widget.cpp src/vtk_opengl_widget.hpp
  src/vector/depth_order.cpp src/vector/depth_order.hpp src/vector/depth_planes.hpp
  src/vector/depth_sort.cpp src/vector/depth_tree.cpp
  src/vector/hidden_primitives.cpp src/vector/hidden_primitives.hpp
  src/vector/picture_geometry.cpp src/vector/picture_geometry.hpp
  src/vector/renderer_capture.cpp src/vector/renderer_capture.hpp
  src/vector/text_capture.cpp src/vector/text_capture.hpp
  src/vector/vector_picture.cpp src/vector/vector_picture.hpp
  src/vector/vector_writers.cpp src/vector/vector_writers.hpp
  src/lesson/blank_screen.cpp src/lesson/blank_screen.hpp
  src/lesson/camera_scene.cpp src/lesson/camera_scene.hpp
  src/lesson/classroom_mode.cpp src/lesson/classroom_mode.hpp
  src/lesson/lesson_controller.cpp src/lesson/lesson_controller.hpp
  src/lesson/lesson_export.cpp src/lesson/lesson_export.hpp
  src/lesson/lesson_handout.cpp src/lesson/lesson_handout.hpp
  src/lesson/lesson_keys.cpp src/lesson/lesson_keys.hpp
  src/lesson/lesson_theme.cpp src/lesson/lesson_theme.hpp
  src/lesson/lesson_view.cpp src/lesson/lesson_view.hpp
  src/lesson/lesson_screens.cpp src/lesson/lesson_screens.hpp
  src/lesson/presenter_view.cpp src/lesson/presenter_view.hpp
  src/lesson/studied_matrix_scene.cpp src/lesson/studied_matrix_scene.hpp
  src/scenes/aircraft_model.cpp src/scenes/aircraft_model.hpp
  src/scenes/aircraft_scene.cpp
  src/scenes/axis_scene.cpp
  src/scenes/gimbal_scene.cpp
  src/scenes/scene.cpp src/scenes/scene_factories.hpp
  src/scenes/sphere_scene.cpp
  src/scenes/gimbal_geometry.hpp src/scenes/sphere_geometry.hpp
  src/scenes/label_layout.cpp src/scenes/label_layout.hpp
  src/scenes/pane_renderer.cpp src/scenes/pane_renderer.hpp
  src/scenes/vtk_text_cache.cpp src/scenes/vtk_text_cache.hpp
  src/scenes/vtk_util.cpp src/scenes/vtk_util.hpp
  src/history/edit_menu.cpp src/history/edit_menu.hpp
  src/history/gesture_bracket.cpp src/history/gesture_bracket.hpp
  src/history/model_history.cpp src/history/model_history.hpp
  src/session/atomic_file.cpp src/session/atomic_file.hpp
  src/session/session_file.cpp
  src/session/session_keeper.cpp)
add_library(rotlab_ui STATIC ${ROTLAB_UI_PUBLIC_HEADERS} ${ROTLAB_UI_SOURCES})
add_library(rotlab::ui ALIAS rotlab_ui)
set_target_properties(rotlab_ui PROPERTIES AUTOMOC ON AUTORCC ON)
# include/rotlab/ui also privately, by its file names: the quoted "rotation_model.hpp" of
# sources written before the split still finds the header.
target_include_directories(rotlab_ui
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/include/rotlab/ui)
target_link_libraries(rotlab_ui
  PUBLIC rotlab::core rotlab::exercise_io rotlab::lesson Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL
  PRIVATE rotlab::tools ${VTK_LIBRARIES} Freetype::Freetype rotlab_warnings nlohmann_json::nlohmann_json)
target_compile_definitions(rotlab_ui PRIVATE ROTLAB_GUI_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS rotlab_ui MODULES ${VTK_LIBRARIES})
rotlab_precompile_headers(rotlab_ui ${ROTLAB_PCH_STD} ${ROTLAB_PCH_QT} ${ROTLAB_PCH_VTK})

# The private headers under src/ for the GUI tests and rotlab-gui's render and export modes
# (none of them includes a VTK header).
add_library(rotlab_ui_internals INTERFACE)
add_library(rotlab::ui_internals ALIAS rotlab_ui_internals)
target_include_directories(rotlab_ui_internals INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/include/rotlab/ui)
target_link_libraries(rotlab_ui_internals INTERFACE rotlab_ui)
