#pragma once
// Fall detection: a run ends when the base drops below a height or tilts
// beyond a roll/pitch bound. Reads the base pose only (q, project
// convention), so it works on ground truth or on an estimate alike.

#include <Eigen/Core>

namespace pab::control {

struct FallParams {
  // m, base origin height below which the robot has fallen. Chosen: 0.6 m is
  // 0.29 m below Mercury's 0.89 m walking height, further than any crouch of
  // the start-up (0.81 m) or of stepping.
  double min_base_height = 0.6;
  // rad, |roll| or |pitch| of the base: the project's fall definition (roll
  // or pitch beyond 0.5 rad).
  double max_tilt = 0.5;
};

struct FallStatus {
  bool fallen = false;
  double time = 0.0;  // s, first tick detected
  long step = 0;      // steps completed when it fell
  bool too_low = false;
  bool tilted = false;
};

class FallDetector {
 public:
  explicit FallDetector(const FallParams& params = {}) : params_(params) {}
  // Returns true once (and keeps status()) when the base at q is fallen.
  bool check(const Eigen::Ref<const Eigen::VectorXd>& q, double time, long steps);
  const FallStatus& status() const { return status_; }

 private:
  FallParams params_;
  FallStatus status_;
};

}  // namespace pab::control
