# The conventions of other tools (SciPy, MATLAB, Eigen, GLM, three.js, Unity, Godot, Blender,
# ROS): code snippets that build a rotation there, the change into each tool's world, and the
# convention detective. Standard C++ on rotlab::core.
add_library(rotlab_tools
  src/conventions.cpp
  src/snippets.cpp
  src/identify.cpp
)
add_library(rotlab::tools ALIAS rotlab_tools)
target_include_directories(rotlab_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rotlab_tools PUBLIC rotlab::core PRIVATE rotlab::support rotlab_warnings)
