list(APPEND CORE_TEST_SOURCES core/test_synth_wheat.cpp core/test_synth_orchard.cpp core/test_synth_cabbage.cpp)
