# CLI end-to-end tests: one plain list of files (paths relative to tests/). test_util.cpp gives scratchDir().
list(APPEND CLI_TEST_SOURCES cli/test_cli_corrupt.cpp fuzz/corrupt_corpus.cpp)
list(APPEND CLI_TEST_SOURCES
  core/test_util.cpp
  cli/test_cli_io.cpp)
list(APPEND CLI_TEST_SOURCES cli/test_cli_plots.cpp)
