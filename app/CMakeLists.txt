# app/: the executables.
#  - rotlab      the command line; links the rotation library only (no Qt, no VTK).
#  - rotlab-serve the classroom server (cpp-httplib, SQLite, OpenSSL); `rotlab serve` hands over
#                to it.
#  - rotlab-gui  the Qt6/VTK explorer (built when ROTLAB_BUILD_GUI is ON). `rotlab gui` and
#                `rotlab render` hand over to it.
add_subdirectory(serve)  # before cli, which needs to know whether rotlab-serve is built
add_subdirectory(cli)
if(ROTLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()
