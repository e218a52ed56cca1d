pab_add_benchmark(qp_bench SOURCES qp_bench.cpp DEPENDS pab::qp)
