list(APPEND CORE_SOURCES src/eval/csv_table.cpp src/eval/metrics.cpp)
