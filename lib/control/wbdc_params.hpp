#pragma once
// Parameters and contact descriptions of the whole-body dynamic controller
// (paper Sec. III-B, Eq. 9-10). Sources: the paper, or the facts file
// (shared/reference/original-implementation-facts.md, "WBDC").

#include <Eigen/Core>
#include <vector>

namespace pab::control {

enum class ContactType {
  kPoint,    // 3-D force at the frame origin (Mercury's feet, facts)
  kSurface,  // 6-D wrench at the frame origin on a rectangular sole (Valkyrie, Atlas)
};

// One active contact. Its reaction is world-aligned: [F] for a point,
// [F; moment about the frame origin] for a surface, matching the
// world-aligned Jacobian rows of the model component.
struct WbdcContact {
  int frame = -1;  // model frame index
  ContactType type = ContactType::kPoint;
  // Upper bound on the normal force, N. Contact transitions ramp it (the
  // caller; facts: 90 <-> 10 N over 0.03 s, 10 -> 200 N at lift-up) and
  // flag the contacts in_transition below.
  double max_normal_force = 0.0;
  // In a contact transition (lift-off or touch-down): the pyramid takes
  // WbdcParams::transition_friction_coefficient.
  bool in_transition = false;
  // [m] a point contact's point in the frame (the robot file's contact_point,
  // which the stance IK and the feet use too); surfaces take the frame origin.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

struct WbdcParams {
  // R, cost on the task relaxation rho, per (m/s^2 or rad/s^2)^2, all nv rows
  // including the floating base (facts: 100). The paper's text asks for
  // "small weights" on the floating-base rows; PAB keeps the facts' 100 on
  // every row: with Fz's weight at 0.001, a cheaper base relaxation lets the
  // QP stop carrying the weight (base rows at 10, 1 or 0.01: Mercury falls
  // within 3-5 steps; a review's probe, 2026-12-21).
  double relaxation_weight = 100.0;
  // W on the tangential force components Fx, Fy, per N^2 (facts: 1.0).
  double tangential_force_weight = 1.0;
  // W on the normal force Fz, per N^2 (facts: 0.001): small, so carrying the
  // weight is cheap and the relaxation rho is what the QP avoids.
  double normal_force_weight = 0.001;
  // W on the contact moments of surface contacts, per (N m)^2 (facts: 1 on
  // the wrench for Valkyrie and Atlas).
  double moment_weight = 1.0;
  // Friction coefficient of the pyramid, - (facts: 0.3), and of the contacts
  // in a transition, - (facts: "mu 0.3 (0.5 in the transition contact)", the
  // release's contact set of the transition phases, both feet).
  double friction_coefficient = 0.3;
  double transition_friction_coefficient = 0.5;
  // Sole half-sizes of surface contacts along the contact frame's x and y, m
  // (facts: 0.08 and 0.05 for Valkyrie and Atlas).
  double sole_half_length = 0.08;
  double sole_half_width = 0.05;
  // Joint-space PD gains of the actuated joints (size nj), 1/s^2 and 1/s; the
  // floating-base rows always use Kp = Kd = 0 (facts). Per-call gains in
  // WbdcInput override these. Facts: stance Kp 300; swing Kp 250-400,
  // Kd 10-15; transition Kp 200-300, Kd 5-10.
  Eigen::VectorXd kp;
  Eigen::VectorXd kd;
  // Actuated-joint indices without an actuator (a humanoid's passive ankles,
  // paper Sec. III-D): their rows join S_f's floating-base rows in the
  // equality of Eq. 9-10, so the QP finds contact forces for which these
  // joints need no torque, and Eq. 10 gives them none. Empty on Mercury,
  // whose passive ankles are not in the controller's model.
  std::vector<int> passive_joints;
  // An ablation, not the paper's Eq. 9-10 (its only inequalities are the
  // friction pyramids and force bounds): the actuated joints' torque limits
  // as QP rows, torque_min <= tau(F, rho) <= torque_max (size nj, N m), so a
  // demand beyond them is met by relaxing the task rather than clipped after
  // the QP, inconsistently with its contact forces. Passive joints are left
  // out (their torque is zero by the equality).
  bool torque_limits = false;
  Eigen::VectorXd torque_min, torque_max;
};

}  // namespace pab::control
