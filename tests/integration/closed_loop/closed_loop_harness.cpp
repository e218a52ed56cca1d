#include "closed_loop_harness.hpp"

#include <Eigen/Geometry>

#include "model/urdf_loader.hpp"

namespace pab::test {

const std::vector<std::string>& mercuryJointOrder() {
  static const std::vector<std::string> order{"r_abduction", "r_hip", "r_knee", "l_abduction", "l_hip", "l_knee"};
  return order;
}

model::Model mercuryControllerModel(const sim::ActuatorParams& actuators) {
  model::ModelOptions options;
  options.jointOrder = mercuryJointOrder();
  const double reflected = actuators.rotor_inertia * actuators.gear_ratio * actuators.gear_ratio;
  for (const std::string& j : options.jointOrder) options.rotorInertia[j] = reflected;
  return model::loadUrdf(mercuryUrdf(), options);
}

runner::SimBackendParams mercurySimParams() {
  runner::SimBackendParams p;
  p.sim.joint_order = mercuryJointOrder();
  return p;
}

ClosedLoop::ClosedLoop(const control::WalkingControllerParams& controller, const runner::SimBackendParams& sim,
                       estimation::EstimatorMode estimator)
    : model_(mercuryControllerModel(sim.sim.actuators)),
      backend_(std::make_unique<runner::SimBackend>(mercuryUrdf(), sim)) {
  estimation::EstimatorParams ep;
  ep.kinematics.actuated_joints = mercuryJointOrder();
  ep.kinematics.ground_height = controller.foot_frame_height;
  estimator_ = estimation::makeEstimator(estimator, model_, ep, backend_->groundTruth());
  controller_ = std::make_unique<control::WalkingController>(model_, controller, *estimator_);
  backend_->place(model_, controller_->startConfiguration());
  sensors_ = backend_->makeSensorData();
}

void ClosedLoop::openLog(const std::string& path, int every) {
  log_.open(path);
  log_every_ = every;
  log_ << "t,phase,x,y,z,roll,pitch,est_x,est_y,est_z,vx,vy,est_vx,est_vy,h_target,"
          "q0,q1,q2,q3,q4,q5,qd0,qd1,qd2,qd3,qd4,qd5,tau0,tau1,tau2,tau3,tau4,tau5,"
          "fz_r,fz_l,sw_r,sw_l,spring_x,spring_y,est_roll,est_pitch\n";
}

void ClosedLoop::logRow() {
  const sim::GroundTruth& t = backend_->simTruth();
  const Eigen::Matrix3d R = Eigen::Quaterniond(t.q[3], t.q[4], t.q[5], t.q[6]).toRotationMatrix();
  const auto& est = controller_->state();
  const JointCommand& c = controller_->command();
  log_ << sensors_.time << ',' << static_cast<int>(controller_->phase().phase) << ',' << t.q[0] << ',' << t.q[1]
       << ',' << t.q[2] << ',' << std::atan2(R(2, 1), R(2, 2)) << ',' << std::asin(-R(2, 0)) << ',' << est.q[0]
       << ',' << est.q[1] << ',' << est.q[2] << ',' << t.v[0] << ',' << t.v[1] << ',' << est.v[0] << ','
       << est.v[1] << ',' << controller_->heightTarget();
  for (int j = 0; j < 6; ++j) log_ << ',' << t.q[7 + j];
  for (int j = 0; j < 6; ++j) log_ << ',' << c.q_desired[j];
  for (int j = 0; j < 6; ++j) log_ << ',' << c.tau_feedforward[j];
  log_ << ',' << t.contact_force(2, backend_->footColumn(0)) << ',' << t.contact_force(2, backend_->footColumn(1)) << ',' << sensors_.foot_contact[0] << ','
       << sensors_.foot_contact[1] << ',' << backend_->springForce().x() << ',' << backend_->springForce().y();
  const Eigen::Matrix3d Re = Eigen::Quaterniond(est.q[3], est.q[4], est.q[5], est.q[6]).normalized().toRotationMatrix();
  log_ << ',' << std::atan2(Re(2, 1), Re(2, 2)) << ',' << std::asin(-Re(2, 0)) << '\n';
}

void ClosedLoop::tick() {
  backend_->read(sensors_);
  const JointCommand& command = controller_->update(sensors_);
  backend_->write(command);
  if (log_every_ > 0 && ticks_ % log_every_ == 0) logRow();
  backend_->advance();
  ++ticks_;
}

LoopResult ClosedLoop::run(double until, long max_steps) {
  LoopResult out;
  const auto& feet = backend_->simTruth();
  while (backend_->simulator().time() < until - 1e-9) {
    tick();
    if (controller_->stepCompleted()) {
      const control::StepRecord& r = controller_->lastStep();
      const int foot = control::index(r.swing);
      metrics_.add(r, feet.foot_position.col(backend_->footColumn(foot)), feet.q.head<2>(), feet.v.head<2>());
    }
    const long steps = controller_->phase().steps;
    if (fall_.check(backend_->simTruth().q, backend_->simulator().time(), steps)) break;
    if (max_steps > 0 && steps >= max_steps) break;
  }
  out.end_time = backend_->simulator().time();
  out.steps = controller_->phase().steps;
  out.fall = fall_.status();
  out.summary = metrics_.summarize();
  out.qp = controller_->qpCounts();
  if (log_.is_open()) log_.flush();
  return out;
}

}  // namespace pab::test
