#pragma once
// Uncertainty analysis of the LIP planner, one axis (paper Sec. IV-B, Eq. 19-30).
//
// With observation error delta (2-vector, |delta| <= delta_M) and landing error
// eta (|eta| <= eta_M), two steps of the planner give (Eq. 21, 26)
//   x'' = A_cc x + zeta,
//   zeta = A_c B K delta + B K delta' + A_c B eta + B eta',
// and V(x) = x' P x changes by (Eq. 23)
//   dV = x'(A_cc' P A_cc - P) x + 2 zeta' P A_cc x + zeta' P zeta
//      <= -a |x|^2 + 2 b |x| + c.
// P solves A_cc' P A_cc - P = -I (Q = I), so a = -lambda_max(-I) = 1 whenever
// the solve succeeds; stability is judged by the spectral radius of A_c and
// P > 0 instead (a stays a computed quantity so the bound is never assumed).
// Outside the ball of Eq. 30, |x| > (b + sqrt(b^2 + a c)) / a, dV < 0.
//
// Step period T: the analysis uses T = 0.33 s, Mercury's swing duration (facts
// file, "Timing"), the interval over which the planner's closed-form prediction
// runs from switch to switch. The full walking cycle (0.01 + 0.03 + 0.33 +
// 0.03 = 0.40 s) cannot be meant: the step map has an eigenvalue at exactly -1
// when T = 2 t' = 0.36 s and is unstable beyond it. At T = 0.33 s the
// eigenvalues are +0.934 and -0.812 for kappa = 0.09 (+0.912 and -0.810 for
// kappa = 0.12); the oscillating one, which makes the velocity reverse every
// step, is the paper's "magnitude 0.8".
//
// Axis: Fig. 5 and Fig. 7 concern the lateral direction (Fig. 7(a) "lateral
// direction phase path"; the reported errors are lateral), so the defaults are
// the y axis of Table I, kappa = 0.09. The paper does not state the axis for
// Fig. 5 explicitly; x (kappa = 0.12) is available through the parameters.

#include <Eigen/Core>

#include "common/input_error.hpp"
#include "planner/step_map.hpp"

namespace pab::planner {

struct UncertaintyParams {
  double gravity = 9.81;      // [m/s^2]
  double height = 0.89;       // [m] CoM height, facts file (Mercury)
  double t_prime = 0.18;      // [s] paper Table I
  double kappa = 0.09;        // [-] paper Table I, lateral axis (see above)
  double step_period = 0.33;  // [s] T, see above
  double step_limit = 0.4;    // [m] paper Sec. IV-B assumption 1
};

// Throws pab::InputError at `where` unless gravity, height, t', T and the step
// limit are > 0 and kappa is finite.
void validate(const UncertaintyParams& params, const SourceLocation& where);

struct ErrorBounds {
  double delta_max = 0.0;  // [m, m/s] bound on |delta|, the CoM state observation error
  double eta_max = 0.0;    // [m] bound on |eta|, the landing location error
};

// The paper's two settings (Sec. IV-B): before MoCap and swing adjustment, and after.
inline constexpr ErrorBounds kPaperErrorsBefore{0.03, 0.045};
inline constexpr ErrorBounds kPaperErrorsAfter{0.002, 0.015};

// States the planner can serve without exceeding the step limit. From Eq. 16
// the planned foot relative to the CoM at the switch is
//   p - x = kappa x + coth(w t') / w * xdot = s x,
// and the step is kinematically feasible when |s x| <= L: a strip around the
// line s x = 0 in the phase plane. "The step" is read as the leg's reach from
// the CoM (Sec. IV-B: a limit "approximating the robot's kinematic limits",
// which bound the hip-to-foot distance). The foot-to-foot step is a function
// of the state too in the error-free loop, p_k - p_{k-1} = K (I - A_c^-1) x_k,
// and its strip is narrower: with Table I's lateral kappa 0.09 its inscribed
// radius is 0.323 m against 0.702, under the 0.467 ball of the paper's
// 0.002 / 0.015 errors, so Fig. 5(b)'s "embedded within the feasible set"
// holds only in the reach reading, the one PAB takes. (The planner's own
// step limits, StepLimits, are the release's, relative to the stance foot.)
struct FeasibleSet {
  Eigen::RowVector2d step_row = Eigen::RowVector2d::Zero();  // s
  double step_limit = 0.0;                                   // [m] L
  // Largest ball around the origin inside the strip: L / |s|.
  double inscribedRadius() const;
  // Largest ball around the origin from which every later step of the
  // error-free closed loop is feasible too: min over j of L / |s A_c^j|.
  double recursive_inscribed_radius = 0.0;
  // The other reading, reported beside (not judged on): the foot-to-foot step
  // of the error-free loop, K (I - A_c^-1) x, and its strip's inscribed radius
  // L / |row| (0 when A_c is singular).
  Eigen::RowVector2d foot_to_foot_row = Eigen::RowVector2d::Zero();
  double foot_to_foot_inscribed_radius = 0.0;
  bool contains(const Eigen::Vector2d& x) const;
};

struct UncertaintyAnalysis {
  UncertaintyParams params;
  StepMap map;
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();  // A_cc' P A_cc - P = -I
  Eigen::Vector2cd eigenvalues = Eigen::Vector2cd::Zero();  // of A_c (one step), Eq. 17
  double spectral_radius = 0.0;                 // max |eigenvalue of A_c|
  bool P_positive_definite = false;
  double a = 0.0;  // Eq. 27
  // b = delta_M b_delta + eta_M b_eta (Eq. 28, norms of the four terms).
  double b_delta = 0.0, b_eta = 0.0;
  // c = sum over every term zeta_i' P zeta_j of |M_i' P M_j| m_i m_j (Eq. 29),
  // grouped as c = c_dd delta_M^2 + c_de delta_M eta_M + c_ee eta_M^2.
  double c_dd = 0.0, c_de = 0.0, c_ee = 0.0;
  FeasibleSet feasible;

  // The analysis holds: A_c Schur stable, P positive definite and a > 0.
  bool stable() const { return spectral_radius < 1.0 && P_positive_definite && a > 0.0; }
};

UncertaintyAnalysis analyzeUncertainty(const UncertaintyParams& params);

struct BallBounds {
  double a = 0.0, b = 0.0, c = 0.0;  // Eq. 27-29
  double radius = 0.0;               // Eq. 30
};

BallBounds ballBounds(const UncertaintyAnalysis& analysis, const ErrorBounds& errors);

// The paper's test (Fig. 5(b)): the ball of Eq. 30 lies inside the feasible
// set, judged on the recursive radius (no later nominal step infeasible either).
bool ballInsideFeasibleSet(const UncertaintyAnalysis& analysis, const BallBounds& ball);

// Right-hand side of Eq. 23 at |x| = x_norm: -a |x|^2 + 2 b |x| + c.
double lyapunovDifferenceBound(const BallBounds& ball, double x_norm);

// dV of Eq. 22 for one realisation of the errors, by stepping Eq. 19 twice.
double lyapunovDifference(const UncertaintyAnalysis& analysis, const Eigen::Vector2d& x,
                          const Eigen::Vector2d& delta, const Eigen::Vector2d& delta_next,
                          double eta, double eta_next);

}  // namespace pab::planner
