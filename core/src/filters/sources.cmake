list(APPEND CORE_SOURCES src/filters/voxel_grid.cpp src/filters/outliers.cpp src/filters/knn_grid.cpp
     src/filters/radius_outliers.cpp src/filters/transforms.cpp)
