list(APPEND CLI_SOURCES cli/common.cpp cli/info.cpp cli/convert.cpp cli/synth.cpp)
list(APPEND CLI_SOURCES cli/heights.cpp cli/plants.cpp cli/trees.cpp cli/evaluate.cpp)
list(APPEND CLI_SOURCES cli/plots.cpp)
