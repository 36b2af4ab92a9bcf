find_package(GTest REQUIRED)
include(GoogleTest)

# Paths the tests need, through a configured header (PDAL style).
configure_file(test_paths.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/test_paths.h @ONLY)

# Core tests: one executable; each module's tests are listed in core/<module>.cmake.
set(CORE_TEST_SOURCES)
set(CORE_TEST_LIBRARIES)  # extra libraries a module's tests need
foreach(module ${CROPCLOUD_CORE_MODULES})
  include(${CMAKE_CURRENT_SOURCE_DIR}/core/${module}.cmake OPTIONAL)
endforeach()
add_executable(core_tests ${CORE_TEST_SOURCES})
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR}
                                              ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(core_tests PRIVATE cropcloud_core GTest::gtest_main nlohmann_json::nlohmann_json
                                         ${CORE_TEST_LIBRARIES})
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# CLI end-to-end tests run the real cropcloud-cli binary.
set(CLI_TEST_SOURCES)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/sources.cmake OPTIONAL)
if(CLI_TEST_SOURCES)
  add_executable(cli_tests ${CLI_TEST_SOURCES})
  target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(cli_tests PRIVATE cropcloud_core GTest::gtest_main nlohmann_json::nlohmann_json)
  add_dependencies(cli_tests cropcloud-cli)
  gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

if(CROPCLOUD_BUILD_GUI)
  include(${CMAKE_CURRENT_SOURCE_DIR}/ui/tests.cmake OPTIONAL)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/tests.cmake OPTIONAL)

# No source file of app/ shares its base name with one of core/ (scripts/check_source_names.sh).
add_test(NAME source_names COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_source_names.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(source_names PROPERTIES TIMEOUT 60 LABELS docs)
