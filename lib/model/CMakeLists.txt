# Rigid-body model from URDF and its algorithms (kinematics, Jacobians, CRBA,
# RNEA, centre of mass). See model/dynamics.hpp for the conventions.
pab_add_component(model
  SOURCES
    center_of_mass.cpp
    configuration.cpp
    crba.cpp
    data.cpp
    jacobians.cpp
    kinematics.cpp
    model.cpp
    rnea.cpp
    urdf_loader.cpp
  DEPENDS pab::common Eigen3::Eigen urdfdom::urdfdom_model)
