# Every .cpp in this folder belongs to the control component (kinematics
# controller, swing trajectory, WBDC, low-level PD, state machine, safety).
file(GLOB control_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pab_add_component(control SOURCES ${control_sources} DEPENDS pab::model pab::qp pab::planner pab::estimation pab::common)
