list(APPEND CORE_TEST_SOURCES core/test_synth_wheat.cpp core/test_synth_orchard.cpp core/test_synth_cabbage.cpp
     core/test_synth_lettuce.cpp core/test_synth_pasture.cpp core/test_synth_maize.cpp)
# The truth writers go through writeAtomically (core/src/io/io.cpp), which links only once the LAS and
# PCD/PLY/ASCII readers and writers are in the tree.
if(EXISTS ${CMAKE_SOURCE_DIR}/core/src/io_las/sources.cmake AND EXISTS ${CMAKE_SOURCE_DIR}/core/src/io_formats/sources.cmake)
  list(APPEND CORE_TEST_SOURCES core/test_synth_truth.cpp)
endif()
