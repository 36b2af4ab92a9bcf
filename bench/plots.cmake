# bench_plots: plot detection (k-means, voting, grid fit) and per-plot heights of 112 plots on a 5 M point field.
add_executable(bench_plots ${CMAKE_CURRENT_LIST_DIR}/bench_plots.cpp)
target_link_libraries(bench_plots PRIVATE cropcloud_core)
