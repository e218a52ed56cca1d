pab_add_benchmark(control_wbdc_bench SOURCES wbdc_bench.cpp DEPENDS pab::control)
pab_add_benchmark(control_core_bench SOURCES control_core_bench.cpp DEPENDS pab::control)
