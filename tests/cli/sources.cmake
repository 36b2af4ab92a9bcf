# CLI end-to-end tests: one file per line (paths relative to tests/). test_util.cpp gives scratchDir().
list(APPEND CLI_TEST_SOURCES
  core/test_util.cpp
  fuzz/corrupt_corpus.cpp
  cli/test_cli_corrupt.cpp
  cli/test_cli_io.cpp
  cli/test_cli_synth.cpp
  cli/test_cli_laz.cpp
  cli/test_cli_laz_copy.cpp
  core/laz_twin_util.cpp
  cli/test_cli_plots.cpp
  cli/test_cli_run.cpp
  cli/test_cli_align.cpp
  cli/test_cli_assemble.cpp
  cli/test_cli_growth.cpp
  cli/test_cli_run_growth.cpp
  cli/test_cli_run_selection.cpp
  cli/test_cli_annotations.cpp
  cli/test_cli_ground.cpp
  cli/test_cli_convert.cpp
  cli/test_cli_threads.cpp
  cli/test_cli_evaluate.cpp
  cli/test_cli_trees_real.cpp
  cli/test_cli_plants.cpp
  cli/test_cli_filter.cpp
  cli/test_cli_trees.cpp
)
