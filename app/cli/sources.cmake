# One subcommand per file; keep one file per line so parallel additions merge cleanly.
list(APPEND CLI_SOURCES
  cli/common.cpp
  cli/ground_args.cpp
  cli/info.cpp
  cli/convert.cpp
  cli/synth.cpp
  cli/ground.cpp
  cli/heights.cpp
  cli/plants.cpp
  cli/trees.cpp
  cli/evaluate.cpp
  cli/plots.cpp
  cli/run.cpp
  cli/align.cpp
  cli/assemble.cpp
  cli/growth.cpp
  cli/filter.cpp
)
