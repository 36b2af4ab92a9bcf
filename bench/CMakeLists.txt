# Benchmarks print figures (points per second, milliseconds); they never assert speed.
# Each benchmark group lists itself in <name>.cmake.
foreach(group io analysis plots ui laz traits register pipeline dense)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${group}.cmake OPTIONAL)
endforeach()
