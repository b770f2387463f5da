# Precompiled third-party headers (clang only). Parsing Qt, VTK, CLI11, GoogleTest and Eigen
# dominates the compile time of the targets that use them (a ui/ source under the sanitizers:
# 17.5 s, 7.1 s with the PCH); each such target precompiles the heavy headers it uses once. Only
# third-party and standard headers go in, so editing project code never rebuilds a PCH. Not
# with GCC 12: from a PCH its late warnings (-Warray-bounds, -Wstringop-overflow, -Wrestrict)
# no longer see the standard headers as system headers and report false positives inside
# std::string. With ccache, set `sloppiness = pch_defines,time_macros,include_file_mtime,
# include_file_ctime` or it compiles these targets uncached.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(rotlab_pch_default ON)
else()
  set(rotlab_pch_default OFF)
endif()
option(ROTLAB_PRECOMPILE_HEADERS "Precompile the heavy third-party headers per target (default: with clang)"
       ${rotlab_pch_default})

set(ROTLAB_PCH_STD <algorithm> <array> <cmath> <functional> <memory> <optional> <string>
  <string_view> <utility> <variant> <vector>)
set(ROTLAB_PCH_QT <QtWidgets>)
set(ROTLAB_PCH_VTK <vtkActor.h> <vtkCamera.h> <vtkMatrix4x4.h> <vtkNew.h> <vtkPolyData.h>
  <vtkPolyDataMapper.h> <vtkProperty.h> <vtkRenderWindow.h> <vtkRenderer.h> <vtkSmartPointer.h>
  <vtkTextActor.h> <vtkTextProperty.h>)
set(ROTLAB_PCH_GTEST <gtest/gtest.h>)

# rotlab_precompile_headers(TARGET HEADER...): HEADER as <name> (a list variable above works).
function(rotlab_precompile_headers target)
  if(ROTLAB_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
