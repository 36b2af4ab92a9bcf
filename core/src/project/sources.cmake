list(APPEND CORE_SOURCES src/project/project_json.cpp src/project/zref_plane.cpp)
list(APPEND CORE_SOURCES src/project/annotations.cpp src/project/annotations_geojson.cpp)
list(APPEND CORE_SOURCES src/project/project_ground.cpp src/project/project_tables.cpp)
