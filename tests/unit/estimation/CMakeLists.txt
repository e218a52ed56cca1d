pab_add_test(estimation_kinematics_test SOURCES kinematics_estimator_test.cpp DEPENDS pab::estimation)
pab_add_test(estimation_filter_test SOURCES base_kalman_filter_test.cpp DEPENDS pab::estimation)
pab_add_test(estimation_mocap_test SOURCES mocap_estimator_test.cpp DEPENDS pab::estimation)
pab_add_test(estimation_interface_test SOURCES estimator_interface_test.cpp DEPENDS pab::estimation)
