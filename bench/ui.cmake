# GUI benchmark: time from opening a map to its first frame, and frame times with full detail and with the
# decimated level of detail, at 2 M and 20 M points. Needs a display (run under xvfb-run); prints, never asserts.
if(CROPCLOUD_BUILD_GUI)
  find_package(Qt5 REQUIRED COMPONENTS Widgets)
  add_executable(bench_ui ui_bench.cpp)
  target_link_libraries(bench_ui PRIVATE cropcloud_ui)
  target_compile_options(bench_ui PRIVATE -Wall -Wextra)
  vtk_module_autoinit(TARGETS bench_ui MODULES ${CROPCLOUD_VTK_MODULES})
endif()
