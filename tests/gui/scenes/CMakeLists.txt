# Scene tests (label gui): each VTK scene rendered offscreen in a plain vtkRenderWindow and
# checked by pixel statistics. Needs an X display: CTest runs it under xvfb-run. Set
# ROTLAB_SCENE_PNG_DIR=<dir> to keep the rendered images for a look.
find_package(VTK REQUIRED COMPONENTS RenderingCore RenderingOpenGL2 IOImage)
add_executable(test_gui_scenes scenes_test.cpp)
target_link_libraries(test_gui_scenes PRIVATE rotlab::ui rotlab::ui_internals ${VTK_LIBRARIES} GTest::gtest GTest::gtest_main rotlab_warnings)
vtk_module_autoinit(TARGETS test_gui_scenes MODULES ${VTK_LIBRARIES})
# tests/gui's launcher (xvfb-run when configured without a display), one display start number
# per test.
rotlab_next_launcher()
rotlab_gtest_group(gui_scenes ${ROTLAB_GUI_TEST_LAUNCHER} $<TARGET_FILE:test_gui_scenes> --gtest_filter=-ScenesGallery.*)
set_tests_properties(gui_scenes PROPERTIES LABELS gui TIMEOUT 600)
# The gallery writes pictures for a look when ROTLAB_SCENE_PNG_DIR is set, and is skipped otherwise.
rotlab_next_launcher()
rotlab_gtest_group(gui_scenes_gallery ${ROTLAB_GUI_TEST_LAUNCHER} $<TARGET_FILE:test_gui_scenes> --gtest_filter=ScenesGallery.*)
set_tests_properties(gui_scenes_gallery PROPERTIES LABELS gui TIMEOUT 300)

# Texts of the 3D panes never overlap (label placement), and the rings' angle numbering.
add_executable(test_gui_label_overlap label_overlap_test.cpp)
target_link_libraries(test_gui_label_overlap PRIVATE rotlab::ui rotlab::ui_internals ${VTK_LIBRARIES} GTest::gtest GTest::gtest_main rotlab_warnings)
vtk_module_autoinit(TARGETS test_gui_label_overlap MODULES ${VTK_LIBRARIES})
rotlab_next_launcher()
rotlab_gtest_group(gui_label_overlap ${ROTLAB_GUI_TEST_LAUNCHER} $<TARGET_FILE:test_gui_label_overlap>)
set_tests_properties(gui_label_overlap PROPERTIES LABELS gui TIMEOUT 300)

# VTK's glyph cache keeps glyphs (scenes/vtk_text_cache.hpp). Its own program: the FreeType
# cache is process-wide. No display needed. ENABLE_EXPORTS: its FT_Load_Glyph counts FreeType's.
find_package(Freetype REQUIRED)
add_executable(test_gui_text_cache text_cache_test.cpp)
set_target_properties(test_gui_text_cache PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(test_gui_text_cache PRIVATE rotlab::ui_internals ${VTK_LIBRARIES} Freetype::Freetype ${CMAKE_DL_LIBS}
  GTest::gtest GTest::gtest_main rotlab_warnings)
vtk_module_autoinit(TARGETS test_gui_text_cache MODULES ${VTK_LIBRARIES})
rotlab_gtest_group(gui_text_cache $<TARGET_FILE:test_gui_text_cache>)
set_tests_properties(gui_text_cache PROPERTIES LABELS gui TIMEOUT 120)

if(COMMAND rotlab_sanitizer_gui_environment)  # sanitizer builds: tests/sanitizer
  rotlab_sanitizer_gui_environment()
endif()
