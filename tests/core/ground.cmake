list(APPEND CORE_TEST_SOURCES core/test_ground.cpp core/test_ground_models.cpp core/test_ground_als.cpp
     core/test_ground_sums.cpp)
# The synthetic-scene tests need the synth module (another branch); they join the build once it is merged.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../core/src/synth/sources.cmake)
  list(APPEND CORE_TEST_SOURCES core/test_ground_scenes.cpp core/test_ground_quality.cpp)
endif()
# Scores on the real airborne files against a TIN of the providers' ground (qhull, as bench_ground_real).
find_library(QHULL_R_LIBRARY qhull_r)
if(QHULL_R_LIBRARY)
  list(APPEND CORE_TEST_SOURCES core/test_ground_real.cpp ${PROJECT_SOURCE_DIR}/bench/ground_truth_tin.cpp)
  list(APPEND CORE_TEST_LIBRARIES ${QHULL_R_LIBRARY})
  set_source_files_properties(core/test_ground_real.cpp PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/bench)
endif()
