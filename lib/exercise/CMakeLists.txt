# The exercise engine.
#  - rotlab_exercise     kinds, generators, solvers, checker, diagnoses, worked solutions and
#                        grading statistics: standard C++ on rotlab::core only (no Qt, no VTK,
#                        no JSON), so the GUI's Exercise panel can link it alone.
#  - rotlab_exercise_io  the files: exercise files and keys (JSON, nlohmann_json), answers CSV
#                        reading from disk, sheets (Markdown, HTML) and reports (HTML, CSV, JSON);
#                        files are read and written atomically by rotlab::support.
# Each family of kinds keeps its generators, solvers, statements, checkers and worked solutions
# together (src/*_kinds.cpp); exercise.cpp, check.cpp and solution.cpp dispatch to them.
add_library(rotlab_exercise
  src/exercise.cpp
  src/check.cpp
  src/solution.cpp
  src/euler_kinds.cpp
  src/matrix_kinds.cpp
  src/quaternion_kinds.cpp
  src/rotation_kinds.cpp
  src/orient_kind.cpp
  src/vector_kinds.cpp
  src/grade.cpp
  src/csv.cpp
  src/phrase.cpp
  src/practice.cpp
  src/roster.cpp
  src/variants.cpp
)
add_library(rotlab::exercise ALIAS rotlab_exercise)
target_include_directories(rotlab_exercise PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rotlab_exercise PUBLIC rotlab::core rotlab::support PRIVATE rotlab_warnings)

find_package(nlohmann_json REQUIRED)
add_library(rotlab_exercise_io
  src/io.cpp
  src/documents.cpp
)
add_library(rotlab::exercise_io ALIAS rotlab_exercise_io)
target_link_libraries(rotlab_exercise_io PUBLIC rotlab::exercise PRIVATE nlohmann_json::nlohmann_json rotlab_warnings)
