pab_add_component(common SOURCES input_error.cpp DEPENDS Eigen3::Eigen)
