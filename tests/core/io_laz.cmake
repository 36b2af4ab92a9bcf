list(APPEND CORE_TEST_SOURCES core/laz_twin_util.cpp core/test_laz_twins.cpp core/test_laz_coder.cpp
  core/test_laz_corrupt.cpp core/test_laz_write.cpp core/test_laz_read.cpp core/test_laz_map_io.cpp
  core/test_laz_sequential.cpp core/test_laz_v1.cpp)
