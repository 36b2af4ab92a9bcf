list(APPEND CORE_SOURCES src/geo/polygon.cpp src/geo/region_raster.cpp src/geo/geojson_read.cpp src/geo/geojson_write.cpp
                         src/geo/units.cpp)
