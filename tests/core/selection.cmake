list(APPEND CORE_TEST_SOURCES core/test_selection.cpp core/test_plants.cpp)
