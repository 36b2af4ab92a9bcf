list(APPEND CORE_SOURCES src/assemble/csv_rows.cpp src/assemble/trajectory.cpp src/assemble/frames.cpp
     src/assemble/assemble_frames.cpp src/assemble/blocks.cpp)
