pab_add_component(qp SOURCES goldfarb_idnani.cpp DEPENDS Eigen3::Eigen pab::common)
