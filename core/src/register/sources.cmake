list(APPEND CORE_SOURCES src/register/kd_tree.cpp src/register/icp.cpp src/register/rigid.cpp)
