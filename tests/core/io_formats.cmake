list(APPEND CORE_TEST_SOURCES
  core/test_io_formats_ascii.cpp
  core/test_io_formats_binary.cpp
  core/test_io_formats_real.cpp)
