pab_add_benchmark(control_wbdc_bench SOURCES wbdc_bench.cpp DEPENDS pab::control)
