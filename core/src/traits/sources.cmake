list(APPEND CORE_SOURCES src/traits/traits.cpp src/traits/hull2d.cpp src/traits/hull3d.cpp)
