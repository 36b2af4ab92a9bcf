list(APPEND CORE_SOURCES src/io/io.cpp src/io/map_units.cpp)
