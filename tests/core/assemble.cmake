list(APPEND CORE_TEST_SOURCES core/test_assemble_trajectory.cpp core/test_assemble_setups.cpp core/test_assemble_blocks.cpp)
