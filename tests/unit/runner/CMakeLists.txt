pab_add_test(config_test SOURCES config_test.cpp DEPENDS pab::config)
pab_add_test(runner_test
  SOURCES experiment_loader_test.cpp lip_backend_test.cpp run_directory_test.cpp expectations_test.cpp
          sim_seed_stats_test.cpp robot_extends_test.cpp lip_residual_test.cpp phase_path_window_test.cpp
          landing_analysis_test.cpp sweep_test.cpp sim_seed_outcome_test.cpp outcome_line_test.cpp
          interrupt_scope_test.cpp figures_test.cpp csv_log_test.cpp sweep_point_result_test.cpp
          expectation_scope_test.cpp reproduce_test.cpp sweep_figures_test.cpp fig7b_window_test.cpp
  DEPENDS pab_runner)
# HardwareLink against a scripted robot; its allocation count replaces the
# global allocator, so it is a binary of its own.
pab_add_test(hardware_link_test SOURCES hardware_link_test.cpp tick_times_test.cpp DEPENDS pab_runner)
pab_add_test(hardware_link_allocation_test SOURCES hardware_link_allocation_test.cpp DEPENDS pab_runner)
