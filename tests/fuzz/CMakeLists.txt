# Fuzz targets for every parser (label fuzz). See tests/fuzz/README.md.
#  - With ROTLAB_BUILD_FUZZ (clang, cmake --preset debug-asan) they are libFuzzer programs and
#    each gets two tests: fuzz.<target> mutates a copy of its seed corpus for
#    ROTLAB_FUZZ_SECONDS, and fuzz.replay.<target> runs every corpus file once.
#  - In any other build (g++) they link a small replay main instead, so fuzz.replay.<target>
#    runs the corpus, with every regression input, in the ordinary test suite too.
add_compile_options(${ROTLAB_FUZZ_COVERAGE})  # libFuzzer coverage (top CMakeLists.txt)
set(ROTLAB_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzz.<target> test mutates its corpus")
set(ROTLAB_FUZZ_SEED 0 CACHE STRING "libFuzzer -seed for the fuzz.<target> tests (0: a new random seed each run)")
set(ROTLAB_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(ROTLAB_FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)

# rotlab_fuzz_target(<name> SOURCES ... LIBS ... [MAX_LEN n]): the program fuzz_<name>, its
# seed corpus corpus/<name>/ and dictionary dict/<name>.dict (if present).
function(rotlab_fuzz_target name)
  cmake_parse_arguments(F "" "MAX_LEN" "SOURCES;LIBS" ${ARGN})
  set(exe fuzz_${name})
  add_executable(${exe} ${F_SOURCES})
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE ${F_LIBS} rotlab_warnings)
  if(ROTLAB_BUILD_FUZZ)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
  endif()
  if(NOT F_MAX_LEN)
    set(F_MAX_LEN 4096)
  endif()
  set(dict ${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
  if(NOT EXISTS ${dict})
    set(dict "")
  endif()
  set(common -DFUZZER=$<TARGET_FILE:${exe}> -DSEED=${ROTLAB_FUZZ_CORPUS}/${name} -DWORK=${ROTLAB_FUZZ_WORK}/${name})
  add_test(NAME fuzz.replay.${name}
           COMMAND ${CMAKE_COMMAND} ${common} -DMODE=replay -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz.replay.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  if(ROTLAB_BUILD_FUZZ)
    add_test(NAME fuzz.${name}
             COMMAND ${CMAKE_COMMAND} ${common} -DMODE=fuzz -DSECONDS=${ROTLAB_FUZZ_SECONDS} -DMAX_LEN=${F_MAX_LEN}
                     -DDICT=${dict} -DFUZZ_SEED=${ROTLAB_FUZZ_SEED} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
    # The run's own limit plus loading and merging the corpus.
    math(EXPR timeout "${ROTLAB_FUZZ_SECONDS} * 2 + 120")
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
  endif()
endfunction()

rotlab_fuzz_target(text_form SOURCES fuzz_text_form.cpp LIBS rotlab::core)
rotlab_fuzz_target(number_list SOURCES fuzz_number_list.cpp LIBS rotlab::core)
rotlab_fuzz_target(euler SOURCES fuzz_euler.cpp LIBS rotlab::core)
# The CLI's option readers are compiled in from app/cli (they depend on the library only).
rotlab_fuzz_target(cli_input SOURCES fuzz_cli_input.cpp ${PROJECT_SOURCE_DIR}/app/cli/input.cpp LIBS rotlab::core)
target_include_directories(fuzz_cli_input PRIVATE ${PROJECT_SOURCE_DIR}/app/cli)

if(TARGET rotlab::exercise_io)
  set(lecture_exercises ${PROJECT_SOURCE_DIR}/examples/exercises/lecture.json)
  rotlab_fuzz_target(exercise_file SOURCES fuzz_exercise_file.cpp LIBS rotlab::exercise_io MAX_LEN 16384)
  rotlab_fuzz_target(answers_csv SOURCES fuzz_answers_csv.cpp LIBS rotlab::exercise_io MAX_LEN 8192)
  rotlab_fuzz_target(check_answer SOURCES fuzz_check_answer.cpp LIBS rotlab::exercise_io)
  foreach(t answers_csv check_answer)
    target_compile_definitions(fuzz_${t} PRIVATE ROTLAB_FUZZ_LECTURE_EXERCISES="${lecture_exercises}")
  endforeach()
endif()

# rotlab serve's request parsing (app/serve: bodies, names, bearer tokens), plain C++.
if(TARGET rotlab_serve_text)
  find_package(nlohmann_json REQUIRED)
  rotlab_fuzz_target(serve_request SOURCES fuzz_serve_request.cpp LIBS rotlab_serve_text nlohmann_json::nlohmann_json MAX_LEN 2048)
endif()

if(TARGET rotlab::lesson)
  rotlab_fuzz_target(lesson SOURCES fuzz_lesson.cpp LIBS rotlab::lesson MAX_LEN 16384)
  target_compile_definitions(fuzz_lesson PRIVATE ROTLAB_FUZZ_LESSON_SOURCE="${PROJECT_SOURCE_DIR}/lessons/fuzz.md")
endif()

# Keyframe files: only ui/src/keyframe_file.cpp (+ its atomic writer), on Qt6::Core (QFile) and
# nlohmann_json; no widgets, no VTK, so it builds with the GUI off too.
find_package(Qt6 QUIET COMPONENTS Core)
find_package(nlohmann_json REQUIRED)
if(Qt6Core_FOUND)
  rotlab_fuzz_target(keyframe_file SOURCES fuzz_keyframe_file.cpp ${PROJECT_SOURCE_DIR}/ui/src/keyframe_file.cpp
                     ${PROJECT_SOURCE_DIR}/ui/src/session/atomic_file.cpp
                     LIBS rotlab::core Qt6::Core nlohmann_json::nlohmann_json)
  target_include_directories(fuzz_keyframe_file PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
else()
  message(STATUS "Qt6 Core not found: no keyframe file fuzz target")
endif()
