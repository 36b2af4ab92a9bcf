# GUI tests: QTest drives the real MainWindow under Xvfb (./test.sh runs ctest under xvfb-run), clicking in the
# view at projected world coordinates. Without a display the executable exits 77 and CTest reports it skipped.
find_package(Qt5 REQUIRED COMPONENTS Test)
add_executable(ui_tests ui/ui_main.cpp ui/ui_fixture.cpp ui/ui_fixture.h ui/test_orchard_workflow.cpp
                        ui/test_orchard_workflow.h ui/test_documents.cpp ui/test_documents.h
                        ui/test_plots.cpp ui/test_plots.h ui/test_viewer_detail.cpp
                        ui/test_viewer_detail.h)
set_target_properties(ui_tests PROPERTIES AUTOMOC ON)
target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR}/ui)
target_link_libraries(ui_tests PRIVATE cropcloud_ui Qt5::Test)
target_compile_options(ui_tests PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS ui_tests MODULES ${CROPCLOUD_VTK_MODULES})
add_test(NAME ui_tests COMMAND ui_tests)
set_tests_properties(ui_tests PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
