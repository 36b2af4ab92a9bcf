list(APPEND CLI_SOURCES cli/common.cpp cli/info.cpp cli/convert.cpp)
list(APPEND CLI_SOURCES cli/heights.cpp cli/plants.cpp cli/trees.cpp cli/evaluate.cpp)
