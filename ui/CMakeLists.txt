# ui/: the Qt6 widgets and the VTK scenes of the explorer. VTK appears only in .cpp files and
# private headers under src/. Debian's VTK Qt module is built for Qt5 and is never linked:
# src/ carries its own Qt6 bridge widget (QOpenGLWidget + vtkGenericOpenGLRenderWindow).
find_package(nlohmann_json REQUIRED)  # keyframe files
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms CommonColor
  FiltersCore FiltersSources FiltersGeneral FiltersModeling
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingGL2PSOpenGL2
  InteractionStyle
  IOGeometry IOPLY IOImage IOExportGL2PS IOOggTheora
)

# Scenes (src/scenes) and widgets (src/) are picked up by glob so that adding a file needs
# no edit here; CONFIGURE_DEPENDS re-globs at build time.
file(GLOB_RECURSE ROTLAB_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp)
add_library(rotlab_ui STATIC ${ROTLAB_UI_SOURCES})
add_library(rotlab::ui ALIAS rotlab_ui)
set_target_properties(rotlab_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(rotlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rotlab_ui
  PUBLIC rotlab::core rotlab::exercise_io rotlab::lesson Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets ${VTK_LIBRARIES}
  PRIVATE rotlab_warnings nlohmann_json::nlohmann_json)
target_compile_definitions(rotlab_ui PRIVATE ROTLAB_GUI_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS rotlab_ui MODULES ${VTK_LIBRARIES})
