list(APPEND CORE_SOURCES src/plots/plot_grid.cpp src/plots/grid_frame.cpp src/plots/plot_grid_json.cpp src/plots/plot_files.cpp src/plots/plot_geometry.cpp
     src/plots/grid_fit.cpp src/plots/grid_cells.cpp src/plots/detect.cpp src/plots/canopy.cpp
     src/plots/measure.cpp src/plots/region_members.cpp src/plots/measure_regions.cpp src/plots/design.cpp src/plots/exports.cpp)
