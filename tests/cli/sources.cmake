# CLI end-to-end tests: one file per line (paths relative to tests/). test_util.cpp gives scratchDir().
list(APPEND CLI_TEST_SOURCES
  core/test_util.cpp
  fuzz/corrupt_corpus.cpp
  cli/test_cli_corrupt.cpp
  cli/test_cli_io.cpp
  cli/test_cli_synth.cpp
  cli/test_cli_laz.cpp
  cli/test_cli_plots.cpp
  cli/test_cli_run.cpp
  cli/test_cli_ground.cpp
  cli/test_cli_convert.cpp
)
