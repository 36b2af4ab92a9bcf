list(APPEND CORE_SOURCES src/selection/selection.cpp src/selection/selection_io.cpp
     src/selection/plants.cpp)
