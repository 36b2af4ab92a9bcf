list(APPEND CORE_TEST_SOURCES core/test_las_roundtrip.cpp core/test_las_real.cpp)
