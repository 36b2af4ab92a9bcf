list(APPEND CORE_TEST_SOURCES core/test_traits.cpp)
# Scene accuracy tests need the synth helper's scenes (and, for maize, the ground helper's models).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../core/src/synth/sources.cmake)
  list(APPEND CORE_TEST_SOURCES core/test_traits_scenes.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../core/src/ground/ransac_plane.cpp)
    list(APPEND CORE_TEST_SOURCES core/test_traits_scenes_ground.cpp)
  endif()
endif()
