list(APPEND CORE_SOURCES src/ground/ground_model.cpp)
