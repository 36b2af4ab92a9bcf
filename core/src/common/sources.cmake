list(APPEND CORE_SOURCES src/common/parallel.cpp)
list(APPEND CORE_SOURCES src/common/error.cpp src/common/progress.cpp src/common/map.cpp src/common/threads.cpp)
list(APPEND CORE_SOURCES src/common/csv_format.cpp)
