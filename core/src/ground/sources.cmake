list(APPEND CORE_SOURCES src/ground/ground_model.cpp src/ground/plane_fit.cpp src/ground/ransac_plane.cpp
     src/ground/plane_models.cpp)
