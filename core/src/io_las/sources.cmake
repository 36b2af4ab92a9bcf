list(APPEND CORE_SOURCES src/io_las/las_header.cpp src/io_las/las_records.cpp src/io_las/las_reader.cpp
                         src/io_las/las_writer.cpp src/io_las/las_scale.cpp)
