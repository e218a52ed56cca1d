#pragma once
// Backend `hardware` of `pab run`: the closed loop of backend `sim` (the same
// estimator, controller and planner code, built by makeClosedLoopSetup) on a
// robot over UDP (HardwareLink). The robot is a real robot's bridge process
// or `pab bridge`, which simulates one. There is no ground truth: the log and
// the metrics are what the robot's own estimate says (landing error against
// the estimated foot, the estimated base velocity), and a fall is the
// estimated base falling (control::FallDetector). The link is opened when the
// backend is built, so a robot that does not answer fails before any run
// directory exists.

#include <memory>
#include <string>

#include "backend.hpp"

namespace pab::runner {

struct Experiment;

class HardwareStepBackend final : public StepBackend {
 public:
  explicit HardwareStepBackend(const Experiment& experiment);  // connects; throws LinkLost
  ~HardwareStepBackend() override;
  std::vector<LogColumn> columns() const override;
  Metrics run(LogSink& log, const RunControl& control) override;
  std::string cutShort() const override { return cut_short_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  std::string cut_short_;  // the lost link's reason, "" while the link held
};

}  // namespace pab::runner
