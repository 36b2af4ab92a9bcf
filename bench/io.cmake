# bench_io: LAS and PCD load speed (cc::readMap) next to pcl::io::loadPCDFile, on 20 M generated points.
add_executable(bench_io ${CMAKE_CURRENT_SOURCE_DIR}/bench_io.cpp)
target_link_libraries(bench_io PRIVATE cropcloud_core ${PCL_LIBRARIES})
target_include_directories(bench_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_io PRIVATE ${PCL_DEFINITIONS})
