# Mercury's closed loop (ODE simulator + control tick) with the closed-loop
# integration tests' harness, linked the same way.
pab_add_benchmark(closed_loop_bench SOURCES closed_loop_bench.cpp DEPENDS pab_test_closed_loop_harness)
