pab_add_test(qp_goldfarb_idnani_test SOURCES goldfarb_idnani_test.cpp DEPENDS pab::qp)
pab_add_test(qp_allocation_test SOURCES qp_allocation_test.cpp DEPENDS pab::qp)
