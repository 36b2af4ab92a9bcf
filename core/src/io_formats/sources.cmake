# PCD/PLY through PCL, ASCII tables on our own (ascii_reader.cpp stays PCL-free for the fuzz build).
list(APPEND CORE_SOURCES
  src/io_formats/ascii_reader.cpp
  src/io_formats/header_check.cpp
  src/io_formats/pcl_reader.cpp
  src/io_formats/binary_writers.cpp
  src/io_formats/csv_writer.cpp)
