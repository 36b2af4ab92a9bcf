list(APPEND CORE_TEST_SOURCES core/test_geo.cpp)
# Writers go through writeAtomically (io.cpp), which links only once the map readers are on main.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../core/src/io_las/sources.cmake AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../core/src/io_formats/sources.cmake)
  list(APPEND CORE_TEST_SOURCES core/test_geo_write.cpp)
endif()
list(APPEND CORE_TEST_SOURCES core/test_units.cpp)
