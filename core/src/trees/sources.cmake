list(APPEND CORE_SOURCES src/trees/trees.cpp)
