list(APPEND CORE_TEST_SOURCES core/test_growth.cpp core/test_growth_dates.cpp core/test_growth_series.cpp
     core/test_growth_project.cpp core/test_growth_align.cpp)
