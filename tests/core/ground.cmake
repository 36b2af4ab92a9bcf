list(APPEND CORE_TEST_SOURCES core/test_ground.cpp core/test_ground_models.cpp core/test_ground_sums.cpp)
# The synthetic-scene tests need the synth module (another branch); they join the build once it is merged.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../core/src/synth/sources.cmake)
  list(APPEND CORE_TEST_SOURCES core/test_ground_scenes.cpp)
endif()
