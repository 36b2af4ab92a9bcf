list(APPEND CORE_TEST_SOURCES core/test_map.cpp core/test_util.cpp core/test_thread_count.cpp core/test_parallel.cpp)
