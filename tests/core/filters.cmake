list(APPEND CORE_TEST_SOURCES core/test_filters.cpp core/test_filters_equivalence.cpp
  core/test_voxel_grid.cpp)
