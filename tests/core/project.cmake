list(APPEND CORE_TEST_SOURCES core/test_annotations.cpp)
list(APPEND CORE_TEST_SOURCES core/test_project_units.cpp)
list(APPEND CORE_TEST_SOURCES core/test_project_tables.cpp)
