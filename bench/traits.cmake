# bench_traits: clustering, k-means, percentiles and the per-plant pipeline next to PCL (needs pcl_ml for Kmeans).
find_package(PCL 1.12 QUIET COMPONENTS common search kdtree segmentation ml)
add_executable(bench_traits ${CMAKE_CURRENT_LIST_DIR}/bench_traits.cpp)
target_link_libraries(bench_traits PRIVATE cropcloud_core ${PCL_LIBRARIES})
target_include_directories(bench_traits SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_traits PRIVATE ${PCL_DEFINITIONS})
if(EXISTS ${CMAKE_SOURCE_DIR}/core/src/filters/sources.cmake AND EXISTS ${CMAKE_SOURCE_DIR}/core/src/ground/ransac_plane.cpp)
  target_compile_definitions(bench_traits PRIVATE CC_HAVE_FILTERS)
endif()
# bench_plant_outliers: the single-plant pipeline's outlier step swept over rules and parameters (issue 14).
add_executable(bench_plant_outliers ${CMAKE_CURRENT_LIST_DIR}/bench_plant_outliers.cpp)
target_link_libraries(bench_plant_outliers PRIVATE cropcloud_core)
target_include_directories(bench_plant_outliers PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/core/src)
