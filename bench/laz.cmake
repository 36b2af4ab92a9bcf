# LAZ decode speed on the largest oracle files, on one and on two threads.
add_executable(bench_laz ${CMAKE_CURRENT_SOURCE_DIR}/bench_laz.cpp)
target_include_directories(bench_laz PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(bench_laz PRIVATE cropcloud_core)
target_compile_definitions(bench_laz PRIVATE CC_BENCH_SHARED_DIR="${CROPCLOUD_SHARED_DIR}")
