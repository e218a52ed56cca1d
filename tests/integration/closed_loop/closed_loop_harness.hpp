#pragma once
// The closed loop of the integration tests: Mercury's URDF in the ODE
// simulator (runner/backends/sim_backend) driven by the full control tick
// (control::WalkingController) with a chosen estimator, ground truth for fall
// detection and the step metrics, and an optional CSV log for plotting.

#include <fstream>
#include <memory>
#include <string>

#include "backends/sim_backend.hpp"
#include "control/fall_detector.hpp"
#include "control/step_metrics.hpp"
#include "control/walking_controller.hpp"
#include "estimation/estimator.hpp"
#include "model/model.hpp"

namespace pab::test {

inline const char* mercuryUrdf() { return PAB_SOURCE_DIR "/robots/mercury/mercury.urdf"; }

// Facts: actuated order right abduction, hip, knee, left abduction, hip, knee.
const std::vector<std::string>& mercuryJointOrder();

// Controller model: the URDF with the SEA rotor inertia reflected through the
// gear (paper Eq. 9: A includes the rotor inertia).
model::Model mercuryControllerModel(const sim::ActuatorParams& actuators);

// The simulated robot of the paper's set-up (model mismatch, passive ankles,
// SEAs, sensor noise), sim::SimParams defaults, with the facts' joint order.
runner::SimBackendParams mercurySimParams();

struct LoopResult {
  double end_time = 0.0;
  long steps = 0;
  control::FallStatus fall;
  control::StepSummary summary;
  control::QpCounts qp;  // WBDC outcomes over the whole run
};

class ClosedLoop {
 public:
  ClosedLoop(const control::WalkingControllerParams& controller, const runner::SimBackendParams& sim,
             estimation::EstimatorMode estimator);

  // Runs until `until` s of simulated time, `max_steps` (> 0) completed steps or a
  // fall, whichever is first. log_every: CSV row every this many ticks (0: none).
  LoopResult run(double until, long max_steps);

  void openLog(const std::string& path, int every);

  runner::SimBackend& backend() { return *backend_; }
  control::WalkingController& controller() { return *controller_; }
  const model::Model& model() const { return model_; }
  const control::StepMetrics& metrics() const { return metrics_; }
  SensorData& sensors() { return sensors_; }
  // One tick: read, update, write, advance (the allocation test counts the
  // same four, written out).
  void tick();

 private:
  void logRow();

  model::Model model_;
  std::unique_ptr<runner::SimBackend> backend_;
  std::unique_ptr<estimation::Estimator> estimator_;
  std::unique_ptr<control::WalkingController> controller_;
  SensorData sensors_;
  control::FallDetector fall_;
  control::StepMetrics metrics_;
  std::ofstream log_;
  int log_every_ = 0;
  long ticks_ = 0;
};

}  // namespace pab::test
