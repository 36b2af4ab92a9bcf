# One subcommand per file; keep one file per line so parallel additions merge cleanly.
list(APPEND CLI_SOURCES
  cli/common.cpp
  cli/ground_args.cpp
  cli/cmd_info.cpp
  cli/cmd_convert.cpp
  cli/cmd_synth.cpp
  cli/cmd_ground.cpp
  cli/cmd_heights.cpp
  cli/cmd_plants.cpp
  cli/cmd_trees.cpp
  cli/cmd_evaluate.cpp
  cli/cmd_plots.cpp
  cli/cmd_run.cpp
  cli/cmd_align.cpp
  cli/cmd_assemble.cpp
  cli/cmd_growth.cpp
  cli/cmd_filter.cpp
)
