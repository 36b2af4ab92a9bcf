list(APPEND CORE_TEST_SOURCES core/test_ground.cpp core/test_ground_models.cpp)
