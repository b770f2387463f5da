# libFuzzer coverage for the fuzz targets (ROTLAB_BUILD_FUZZ only; top CMakeLists.txt).
add_compile_options(${ROTLAB_FUZZ_COVERAGE})
# Text, HTML and file helpers of every layer (standard C++ only): rotlab::support.
add_subdirectory(support)

# The rotation library: standard C++ and GLM only. It links nothing but GLM and
# rotlab::support, so a stray Qt or VTK include fails to build.
add_library(rotlab_core
  src/angle.cpp
  src/quaternion.cpp
  src/matrix.cpp
  src/euler.cpp
  src/presets.cpp
  src/axis_angle.cpp
  src/align.cpp
  src/drag_geometry.cpp
  src/interpolation.cpp
  src/random.cpp
  src/rotation.cpp
  src/text_form.cpp
  src/animation.cpp
  src/views.cpp
  src/arcball.cpp
)
add_library(rotlab::core ALIAS rotlab_core)
target_include_directories(rotlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rotlab_core PUBLIC glm::glm rotlab::support PRIVATE rotlab_warnings)
# GLM: radians everywhere, no deprecated implicit conversions.
target_compile_definitions(rotlab_core PUBLIC GLM_FORCE_RADIANS GLM_FORCE_CTOR_INIT)
# The library never reads errno after a math function: without it std::sqrt is the bare
# instruction (no compare and call into libm for a negative operand), with the same results.
target_compile_options(rotlab_core PRIVATE -fno-math-errno)

# The exercise engine: its own targets, built on rotlab::core.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/exercise/CMakeLists.txt)
  add_subdirectory(exercise)
endif()

# Lessons: rotlab::lesson, on the library and the exercise engine.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lesson/CMakeLists.txt AND TARGET rotlab_exercise_io)
  add_subdirectory(lesson)
endif()

# The conventions of other tools: snippets and the convention detective.
add_subdirectory(tools)
