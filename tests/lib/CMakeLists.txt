# Library tests (label lib): an independent check of the rotation library against the
# lecture's equations, properties, and Eigen as a second implementation (tests only).
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)  # test_json_writer: the independent JSON implementation

add_executable(rotlab_lib_tests
  test_angle.cpp
  test_basic_rotations.cpp
  test_camera_presets.cpp
  test_axis_angle.cpp
  test_quaternion.cpp
  test_euler.cpp
  test_round_trips.cpp
  test_eigen_crosscheck.cpp
  test_align.cpp
  test_drag_geometry.cpp
  test_interpolation.cpp
  test_random.cpp
  test_random_pinned.cpp
  test_text_form.cpp
  test_edges.cpp
  test_exercise.cpp
  test_matrix_class.cpp
  test_support_lib.cpp
  test_json_writer.cpp
  test_animation.cpp
  test_arcball.cpp
  test_fast_paths.cpp
  test_shortest_double.cpp
)
target_link_libraries(rotlab_lib_tests PRIVATE rotlab::core GTest::gtest_main Eigen3::Eigen nlohmann_json::nlohmann_json rotlab_warnings)
rotlab_precompile_headers(rotlab_lib_tests ${ROTLAB_PCH_STD} ${ROTLAB_PCH_GTEST} <Eigen/Geometry> <Eigen/SVD>)

# PRE_TEST discovery: a broken library makes tests fail, not the build.
gtest_discover_tests(rotlab_lib_tests
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS lib TIMEOUT 120)
