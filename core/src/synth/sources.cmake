list(APPEND CORE_SOURCES src/synth/synth_util.cpp src/synth/wheat_plots.cpp src/synth/orchard.cpp
     src/synth/lettuce_pots.cpp src/synth/pasture.cpp src/synth/cabbage_strip.cpp src/synth/maize_rows.cpp
     src/synth/truth_csv.cpp)
