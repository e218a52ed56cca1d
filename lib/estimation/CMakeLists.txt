# State estimation (paper Sec. V-A, V-B): kinematics estimator, MoCap/kinematics
# Kalman fusion, and the oracle used by tests and ablations.
pab_add_component(estimation
  SOURCES
    base_kalman_filter.cpp
    delayed_base_filter.cpp
    encoder_joints.cpp
    estimator.cpp
    kinematics_estimator.cpp
    mocap_estimator.cpp
    oracle_estimator.cpp
    orientation.cpp
  DEPENDS pab::model pab::common Eigen3::Eigen)
