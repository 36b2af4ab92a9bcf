list(APPEND CORE_TEST_SOURCES core/test_las_roundtrip.cpp core/test_las_real.cpp)
list(APPEND CORE_TEST_SOURCES core/test_las_formats.cpp)
list(APPEND CORE_TEST_SOURCES core/test_las_corpus.cpp fuzz/corrupt_corpus.cpp)
list(APPEND CORE_TEST_SOURCES core/test_las_misc.cpp)
