list(APPEND CORE_TEST_SOURCES core/test_annotations.cpp)
