# Analysis benchmarks: filters and ground models against PCL on a generated field; ground scores on real files.
add_executable(bench_ground bench_ground.cpp)
target_link_libraries(bench_ground PRIVATE cropcloud_core ${PCL_LIBRARIES})
target_include_directories(bench_ground SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_ground PRIVATE ${PCL_DEFINITIONS})

find_library(QHULL_R_LIBRARY qhull_r)
if(QHULL_R_LIBRARY)
  add_executable(bench_ground_real bench_ground_real.cpp ground_truth_tin.cpp)
  target_link_libraries(bench_ground_real PRIVATE cropcloud_core ${PCL_LIBRARIES} ${QHULL_R_LIBRARY})
  target_include_directories(bench_ground_real SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(bench_ground_real PRIVATE ${PCL_DEFINITIONS}
                             CC_REAL_DATA_DIR="${CROPCLOUD_SHARED_DIR}/data/real")
endif()
