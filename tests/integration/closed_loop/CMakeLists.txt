# Closed-loop integration tests: the control tick on the simulated Mercury,
# brought up in stages (hung, held by the virtual spring, released). The
# harness is the library pab_test_closed_loop_harness (tests/CMakeLists.txt).
foreach(name IN ITEMS hung_tracking standing stepping allocation metrics release_push)
  pab_add_test(closed_loop_${name} SOURCES ${name}_test.cpp DEPENDS pab_test_closed_loop_harness LABELS integration)
endforeach()
