pab_add_component(planner
  SOURCES
    lip_planner.cpp
    step_map.cpp
    discrete_lyapunov.cpp
    uncertainty.cpp
  DEPENDS pab::common Eigen3::Eigen)
