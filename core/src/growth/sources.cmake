list(APPEND CORE_SOURCES src/growth/growth_dates.cpp src/growth/growth_heights.cpp src/growth/growth_table.cpp
     src/growth/growth_run.cpp
     src/growth/growth_project.cpp)
