# Lessons: the lesson file format, its Markdown/TeX subset typeset as rich-text HTML,
# and the shipped lecture's location. Standard C++ on the library and the exercise engine only
# (no Qt, no VTK), so the CLI can check a lesson and the parser can be fuzzed.
add_library(rotlab_lesson
  src/lesson.cpp
  src/markdown.cpp
  src/tex.cpp
)
add_library(rotlab::lesson ALIAS rotlab_lesson)
target_include_directories(rotlab_lesson PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rotlab_lesson PUBLIC rotlab::core rotlab::exercise PRIVATE rotlab::exercise_io rotlab_warnings)
# An uninstalled build finds the shipped lesson in the source tree (shippedLessonPath).
target_compile_definitions(rotlab_lesson PRIVATE ROTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
