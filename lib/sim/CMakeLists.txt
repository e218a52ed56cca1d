# ODE simulation backend: bodies and joints from the URDF, SEA actuators,
# passive ankles, foot contacts and switches, IMU / encoder / MoCap models.
pab_add_component(sim
  SOURCES
    sim_params.cpp
    robot_description.cpp
    ode_robot.cpp
    ground_contact.cpp
    terrain_contact.cpp
    sea_actuator.cpp
    imu_model.cpp
    mocap_model.cpp
    simulator.cpp
  DEPENDS pab::common pab::model pab::terrain Eigen3::Eigen PkgConfig::ODE urdfdom::urdfdom_model)
