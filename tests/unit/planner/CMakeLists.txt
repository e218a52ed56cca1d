pab_add_test(planner_test
  SOURCES lip_planner_test.cpp step_map_test.cpp uncertainty_test.cpp
  DEPENDS pab::planner)
