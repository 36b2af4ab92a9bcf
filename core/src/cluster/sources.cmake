list(APPEND CORE_SOURCES src/cluster/euclidean.cpp src/cluster/euclidean_columns.cpp src/cluster/kmeans.cpp src/cluster/kmeans_seed.cpp src/cluster/split.cpp src/cluster/stem_peaks.cpp)
