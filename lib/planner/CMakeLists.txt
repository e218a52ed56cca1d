pab_add_component(planner
  SOURCES lip_planner.cpp
  DEPENDS pab::common Eigen3::Eigen)
