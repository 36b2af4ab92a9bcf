list(APPEND CORE_SOURCES src/heights/heights.cpp)
