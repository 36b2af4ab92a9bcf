list(APPEND CORE_TEST_SOURCES core/test_heights.cpp)
list(APPEND CORE_TEST_SOURCES core/test_regions_heights.cpp)
