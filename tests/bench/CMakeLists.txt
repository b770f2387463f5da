# Benchmarks (Google Benchmark): rotlab side by side with GLM and Eigen on the same inputs.
#  - rotlab_bench     timings (matrix <-> quaternion, Euler extraction, slerp, rotating a
#                     vector, parse + convert per line, `rotlab convert --batch` of 10^5 lines)
#                     and a summary of the ratios rotlab / GLM and rotlab / Eigen.
#  - rotlab_batch_bench  `rotlab convert --batch` to a file: lines/s, peak RSS, and the
#                     limits of this machine (write bandwidth, std::to_chars per double).
#  - rotlab_accuracy  the largest angle error against a long double reference, random
#                     rotations and near gimbal lock.
# Both take --markdown to print their summary as a Markdown table (for the README).
# They are not tests; two smoke runs (label bench) only keep them from rotting.
find_package(benchmark REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_library(rotlab_bench_support INTERFACE)
target_link_libraries(rotlab_bench_support INTERFACE rotlab::core Eigen3::Eigen)
# GLM's Euler extraction lives in gtx/euler_angles.hpp, which needs GLM_ENABLE_EXPERIMENTAL.
target_compile_definitions(rotlab_bench_support INTERFACE GLM_ENABLE_EXPERIMENTAL)

add_executable(rotlab_bench rotlab_bench.cpp)
target_link_libraries(rotlab_bench PRIVATE rotlab_bench_support benchmark::benchmark rotlab_warnings)
# The CLI timed by the batch benchmark; --rotlab-cli=PATH or $ROTLAB_CLI override it.
target_compile_definitions(rotlab_bench PRIVATE ROTLAB_CLI_PATH="${CMAKE_BINARY_DIR}/bin/rotlab")
if(TARGET rotlab)
  add_dependencies(rotlab_bench rotlab)  # never time a stale CLI
endif()

# `rotlab convert --batch` as whole processes writing to a file, with lines/s, peak RSS and
# the machine's limits (write bandwidth, std::to_chars per double).
add_executable(rotlab_batch_bench batch_bench.cpp)
target_link_libraries(rotlab_batch_bench PRIVATE rotlab::core rotlab_warnings)
target_compile_definitions(rotlab_batch_bench PRIVATE ROTLAB_CLI_PATH="${CMAKE_BINARY_DIR}/bin/rotlab")
if(TARGET rotlab)
  add_dependencies(rotlab_batch_bench rotlab)
endif()

add_executable(rotlab_accuracy rotlab_accuracy.cpp)
target_link_libraries(rotlab_accuracy PRIVATE rotlab_bench_support rotlab_warnings)

# Smoke runs only: each program first checks that the three libraries agree on the inputs
# (so a convention mix-up fails here) and exits non-zero when nothing ran.
add_test(NAME bench_smoke
  COMMAND rotlab_bench --items=256 --benchmark_min_time=0.01 "--benchmark_filter=^(m2q|q2m|rotate)/")
add_test(NAME accuracy_smoke COMMAND rotlab_accuracy --samples=2000)
add_test(NAME batch_bench_smoke COMMAND rotlab_batch_bench --lines=500 --repeat=1 --rss-lines=1000)
set_tests_properties(bench_smoke accuracy_smoke batch_bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
