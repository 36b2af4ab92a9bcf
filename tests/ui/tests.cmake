# GUI tests: QTest drives the real MainWindow under Xvfb (./test.sh runs ctest under xvfb-run), clicking in the
# view at projected world coordinates. Without a display the executable exits 77 and CTest reports it skipped.
find_package(Qt5 REQUIRED COMPONENTS Test)
add_executable(ui_tests ui/ui_main.cpp ui/ui_fixture.cpp ui/ui_fixture.h ui/test_orchard_workflow.cpp
                        ui/test_orchard_workflow.h ui/test_documents.cpp ui/test_documents.h
                        ui/test_plots.cpp ui/test_plots.h ui/test_selection.cpp ui/test_selection.h
                        ui/edit_fixture.cpp ui/edit_fixture.h ui/test_plot_edit.cpp ui/test_plot_edit.h
                        ui/test_annotate.cpp ui/test_annotate.h
                        ui/test_growth.cpp ui/test_growth.h
                        ui/test_growth_hand.cpp ui/test_growth_hand.h
                        ui/test_growth_align.cpp ui/test_growth_align.h
                        ui/test_viewer_detail.cpp ui/test_viewer_detail.h)
target_sources(ui_tests PRIVATE ui/test_help.cpp ui/test_help.h)
target_sources(ui_tests PRIVATE ui/test_real_data.cpp ui/test_real_data.h)
target_sources(ui_tests PRIVATE ui/test_soil_free.cpp ui/test_soil_free.h)
target_sources(ui_tests PRIVATE ui/test_units.cpp ui/test_units.h)
target_sources(ui_tests PRIVATE ui/test_one_set.cpp ui/test_one_set.h)
set_source_files_properties(ui/test_help.cpp PROPERTIES COMPILE_DEFINITIONS
    "CROPCLOUD_TEST_PROJECT_VERSION=\"${PROJECT_VERSION}\";CROPCLOUD_TEST_PCL_VERSION=\"${PCL_VERSION}\"")
set_target_properties(ui_tests PROPERTIES AUTOMOC ON)
target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR}/ui)
target_link_libraries(ui_tests PRIVATE cropcloud_ui Qt5::Test)
target_compile_options(ui_tests PRIVATE -Wall -Wextra)
# AnnotateTest runs `cropcloud-cli run` on the project it saved.
add_dependencies(ui_tests cropcloud-cli)
vtk_module_autoinit(TARGETS ui_tests MODULES ${CROPCLOUD_VTK_MODULES})
add_test(NAME ui_tests COMMAND ui_tests)
set_tests_properties(ui_tests PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
# `cropcloud --help` needs no display (it aborted with 134 without one, issue 14).
add_test(NAME gui_help_without_display
         COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM $<TARGET_FILE:cropcloud> --help)
set_tests_properties(gui_help_without_display PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "--screenshot <PATH>")
# --threads as the CLI has it: listed in the help, a count that is not one refused before any window opens.
add_test(NAME gui_help_lists_threads
         COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM $<TARGET_FILE:cropcloud> --help)
set_tests_properties(gui_help_lists_threads PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "--threads <N>")
foreach(bad 0 many 2000)
  add_test(NAME gui_threads_refuses_${bad} COMMAND env QT_QPA_PLATFORM=offscreen $<TARGET_FILE:cropcloud> --threads ${bad})
  set_tests_properties(gui_threads_refuses_${bad} PROPERTIES TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "--threads ${bad}: not a thread count")
endforeach()

# The user guide's screenshots: scripts/make_screenshots.sh writes every one into a scratch folder and png_check
# rejects blank renders; the same script regenerates docs/screenshots.
add_executable(png_check ui/png_check.cpp)
target_link_libraries(png_check PRIVATE Qt5::Gui)
add_test(NAME docs_screenshots
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/make_screenshots.sh --bin ${CMAKE_BINARY_DIR}/bin
                 --check $<TARGET_FILE:png_check> ${CMAKE_CURRENT_BINARY_DIR}/screenshots-test)
set_tests_properties(docs_screenshots PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS docs)
