list(APPEND CORE_TEST_SOURCES core/test_plots_detect.cpp core/test_plot_grid.cpp core/test_plots_measure.cpp
     core/test_plots_parallel.cpp core/test_plots_layouts.cpp core/test_plots_sweep.cpp
     core/test_plots_real_maize.cpp core/test_plots_hetero.cpp core/test_plots_regions.cpp
     core/test_grid_frame.cpp)
