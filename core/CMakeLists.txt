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
if(CROPCLOUD_NO_SIMD)
  # Public: tests include core's internal headers (the sorting networks), which must agree with the library.
  target_compile_definitions(cropcloud_core PUBLIC CC_NO_SIMD)
endif()
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|i.86)$")
  # Fused multiply-adds round once where x86-64's baseline (no FMA) rounds twice: without contraction the scalar
  # loops give the numbers they give on x86, which the tests' thresholds and byte-for-byte outputs assume.
  target_compile_options(cropcloud_core PUBLIC -ffp-contract=off)
endif()
