list(APPEND CORE_SOURCES src/ground/ground_model.cpp src/ground/plane_fit.cpp src/ground/ransac_plane.cpp
     src/ground/plane_models.cpp src/ground/ground_quality.cpp)
list(APPEND CORE_SOURCES src/ground/dtm_grid.cpp src/ground/local_ground.cpp src/ground/plateaus.cpp
     src/ground/weighted_sum.cpp src/ground/inverse_distance_sums.cpp)
