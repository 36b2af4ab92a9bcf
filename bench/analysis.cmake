# Analysis benchmarks: filters and ground models against PCL on a generated field; ground scores on real files.
add_executable(bench_ground bench_ground.cpp)
target_link_libraries(bench_ground PRIVATE cropcloud_core ${PCL_LIBRARIES})
target_include_directories(bench_ground SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_ground PRIVATE ${PCL_DEFINITIONS})
