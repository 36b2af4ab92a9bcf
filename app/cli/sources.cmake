list(APPEND CLI_SOURCES cli/common.cpp cli/info.cpp cli/convert.cpp)
list(APPEND CLI_SOURCES cli/plots.cpp)
