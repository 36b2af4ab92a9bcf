list(APPEND CORE_SOURCES src/project/project_json.cpp src/project/zref_plane.cpp)
