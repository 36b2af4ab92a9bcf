list(APPEND CORE_SOURCES src/heights/heights.cpp src/heights/regions_heights.cpp)
