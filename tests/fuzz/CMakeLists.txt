# A separate small clang build of the readers under libFuzzer + AddressSanitizer (the main build uses g++).
# Configured and run by run_fuzz.sh from the CTest tests in tests.cmake; sources are listed explicitly.
cmake_minimum_required(VERSION 3.18)
project(cropcloud_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 REQUIRED NO_MODULE)

get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(CORE ${ROOT}/core/src)
set(SAN -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer -g -O1)

add_library(fuzz_common STATIC ${CORE}/common/error.cpp ${CORE}/common/progress.cpp ${CORE}/common/map.cpp
            ${CORE}/common/threads.cpp ${CORE}/common/parallel.cpp ${CORE}/geo/units.cpp)
# The LAZ codec (io_laz): the LAS reader decodes LAZ through it, and fuzz_laz drives it directly.
set(LAZ_CODEC arith_models arith_encoder int_codec item_common items_point10 items_point10_v1 items_point14 items_wavepacket
              item_common_enc items_point10_enc items_point14_enc chunk_table laz_source laz_vlr laz_decoder
              laz_sequential laz_encoder)
list(TRANSFORM LAZ_CODEC PREPEND ${CORE}/io_laz/)
list(TRANSFORM LAZ_CODEC APPEND .cpp)
add_library(fuzz_laz_codec STATIC ${LAZ_CODEC})
add_library(fuzz_las_reader STATIC ${CORE}/io_las/las_header.cpp ${CORE}/io_las/las_records.cpp
                                   ${CORE}/io_las/las_reader.cpp ${CORE}/io_laz/laz_reader.cpp)
foreach(lib fuzz_common fuzz_laz_codec fuzz_las_reader)
  target_include_directories(${lib} PUBLIC ${ROOT}/core/include ${CORE})
  target_link_libraries(${lib} PUBLIC Eigen3::Eigen)
  target_compile_options(${lib} PRIVATE ${SAN})
endforeach()
target_link_libraries(fuzz_laz_codec PUBLIC fuzz_common)
target_link_libraries(fuzz_las_reader PUBLIC fuzz_laz_codec fuzz_common)

add_executable(fuzz_las fuzz_las.cpp)
target_link_libraries(fuzz_las PRIVATE fuzz_las_reader)
add_executable(fuzz_laz fuzz_laz.cpp)
target_link_libraries(fuzz_laz PRIVATE fuzz_laz_codec)

# The ASCII reader is PCL-free by design (see core/src/io_formats/sources.cmake); built when it is present.
set(ASCII_SOURCES ${CORE}/io_formats/ascii_reader.cpp)
foreach(helper header_check.cpp huge_pages.cpp)
  if(EXISTS ${CORE}/io_formats/${helper})
    list(APPEND ASCII_SOURCES ${CORE}/io_formats/${helper})
  endif()
endforeach()
if(EXISTS ${CORE}/io_formats/ascii_reader.cpp)
  add_library(fuzz_ascii_reader STATIC ${ASCII_SOURCES})
  target_include_directories(fuzz_ascii_reader PUBLIC ${ROOT}/core/include ${CORE})
  target_link_libraries(fuzz_ascii_reader PUBLIC fuzz_common)
  target_compile_options(fuzz_ascii_reader PRIVATE ${SAN})
  add_executable(fuzz_ascii fuzz_ascii.cpp)
  target_link_libraries(fuzz_ascii PRIVATE fuzz_ascii_reader)
endif()

foreach(t fuzz_las fuzz_laz fuzz_ascii)
  if(TARGET ${t})
    target_compile_options(${t} PRIVATE ${SAN})
    target_link_options(${t} PRIVATE -fsanitize=fuzzer,address)
  endif()
endforeach()

add_executable(make_corpus make_corpus.cpp ${CMAKE_CURRENT_SOURCE_DIR}/corrupt_corpus.cpp)
target_include_directories(make_corpus PRIVATE ${ROOT}/tests)
# LAZ seeds are compressed by our encoder (built instrumented, so the link needs the sanitizer runtime).
target_link_libraries(make_corpus PRIVATE fuzz_laz_codec)
target_link_options(make_corpus PRIVATE -fsanitize=address)
