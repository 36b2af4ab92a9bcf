list(APPEND CORE_TEST_SOURCES core/test_cluster.cpp core/test_cluster_equivalence.cpp core/test_stem_peaks.cpp core/test_plant_order.cpp)
