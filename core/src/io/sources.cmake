list(APPEND CORE_SOURCES src/io/io.cpp)
