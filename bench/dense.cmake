# bench_dense: neighbourhood routines (weighted-sum, statistical and radius outliers) on a dense seedling scan.
add_executable(bench_dense ${CMAKE_CURRENT_LIST_DIR}/bench_dense.cpp)
target_link_libraries(bench_dense PRIVATE cropcloud_core)
