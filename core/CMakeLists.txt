# libcropcloud_core: Eigen + PCL, no Qt, no VTK. Each module folder lists its own sources in sources.cmake
# (explicit lists, no globbing), appending paths relative to this folder to CORE_SOURCES.
set(CORE_SOURCES)
foreach(module ${CROPCLOUD_CORE_MODULES})
  include(${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/sources.cmake OPTIONAL)
endforeach()

add_library(cropcloud_core STATIC ${CORE_SOURCES})
target_include_directories(cropcloud_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cropcloud_core PUBLIC Eigen3::Eigen Threads::Threads
                                     PRIVATE nlohmann_json::nlohmann_json ${PCL_LIBRARIES})
target_include_directories(cropcloud_core SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(cropcloud_core PRIVATE ${PCL_DEFINITIONS})
target_compile_options(cropcloud_core PRIVATE -Wall -Wextra)
