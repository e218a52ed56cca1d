pab_add_benchmark(sim_step_bench SOURCES sim_step_bench.cpp DEPENDS pab::sim mujoco::mujoco)
