# bench_traits: clustering, k-means, percentiles and the per-plant pipeline next to PCL (needs pcl_ml for Kmeans).
find_package(PCL 1.12 QUIET COMPONENTS common search kdtree segmentation ml)
add_executable(bench_traits ${CMAKE_CURRENT_LIST_DIR}/bench_traits.cpp)
target_link_libraries(bench_traits PRIVATE cropcloud_core ${PCL_LIBRARIES})
target_include_directories(bench_traits SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_traits PRIVATE ${PCL_DEFINITIONS})
if(EXISTS ${CMAKE_SOURCE_DIR}/core/src/filters/sources.cmake AND EXISTS ${CMAKE_SOURCE_DIR}/core/src/ground/ransac_plane.cpp)
  target_compile_definitions(bench_traits PRIVATE CC_HAVE_FILTERS)
endif()
