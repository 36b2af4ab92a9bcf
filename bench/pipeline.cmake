# bench_pipeline: issue 3's whole field pipeline (voxel, outliers, ground, clustering, plot percentiles) and its memory.
add_executable(bench_pipeline ${CMAKE_CURRENT_LIST_DIR}/bench_pipeline.cpp)
target_link_libraries(bench_pipeline PRIVATE cropcloud_core)
