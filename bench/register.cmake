# bench_register: ICP alignment speed (points per second) and frame assembly speed on generated scenes.
add_executable(bench_register ${CMAKE_CURRENT_LIST_DIR}/bench_register.cpp)
target_link_libraries(bench_register PRIVATE cropcloud_core)
target_include_directories(bench_register PRIVATE ${CMAKE_SOURCE_DIR}/tests)
