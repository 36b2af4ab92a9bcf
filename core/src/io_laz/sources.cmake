list(APPEND CORE_SOURCES
  src/io_laz/arith_models.cpp
  src/io_laz/arith_encoder.cpp
  src/io_laz/int_codec.cpp
  src/io_laz/item_common.cpp
  src/io_laz/items_point10.cpp
  src/io_laz/items_point10_v1.cpp
  src/io_laz/items_point14.cpp
  src/io_laz/chunk_table.cpp
  src/io_laz/laz_source.cpp
  src/io_laz/laz_vlr.cpp
  src/io_laz/laz_decoder.cpp
  src/io_laz/laz_sequential.cpp
  src/io_laz/laz_reader.cpp
  src/io_laz/laz_writer.cpp
  src/io_laz/record_copy.cpp)
list(APPEND CORE_SOURCES
  src/io_laz/item_common_enc.cpp
  src/io_laz/items_point10_enc.cpp
  src/io_laz/items_point14_enc.cpp
  src/io_laz/laz_encoder.cpp)
