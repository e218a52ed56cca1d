// The base Kalman filter against the batch weighted least-squares (MAP)
// solution of the same linear-Gaussian problem, and the delayed-packet
// re-filtering against undelayed / exactly-timed references.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

#include "estimation/base_kalman_filter.hpp"
#include "estimation/delayed_base_filter.hpp"

namespace pab::estimation {
namespace {

struct Measurement {
  int tick;
  int row;  // 0 position, 1 velocity
  Eigen::Vector3d value;
  double variance;
};

// The filtered estimate at the last tick equals the last block of the
// minimiser of
//   |x0 - m0|^2_{P0^-1} + sum_k |x_k - F_k x_{k-1}|^2_{Q_k^-1} + sum |z - H x_k|^2_{r^-1},
// and the filter covariance the last diagonal block of the inverse normal matrix.
// The acceleration input a_k enters the residual as x_k - F_k x_{k-1} - G_k a_k.
TEST(BaseKalmanFilter, MatchesBatchWeightedLeastSquares) {
  const double q = 10.0;  // [m^2/s^3]
  const int N = 60;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> time(N + 1, 0.0);
  for (int k = 1; k <= N; ++k) time[k] = time[k - 1] + 0.01 * (1.0 + 0.5 * uniform(rng));  // irregular ticks
  std::vector<Measurement> measurements;
  for (int k = 1; k <= N; ++k) {
    measurements.push_back({k, 1, Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)), 0.05 * 0.05});
    if (k % 3 == 0) {
      measurements.push_back({k, 0, Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)), 0.01 * 0.01});
      measurements.push_back({k, 0, Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)), 0.02 * 0.02});
    }
  }
  std::vector<Eigen::Vector3d> acceleration(N + 1, Eigen::Vector3d::Zero());  // [m/s^2] measured input
  for (int k = 1; k <= N; ++k) acceleration[k] = 3.0 * Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
  const Eigen::Vector3d p0(0.3, -0.2, 0.9), v0(0.1, 0.0, -0.1);
  const double var_p0 = 0.5, var_v0 = 0.04;

  BaseKalmanFilter filter(q);
  filter.reset(p0, v0, var_p0, var_v0);
  std::size_t next = 0;
  for (int k = 1; k <= N; ++k) {
    filter.predict(time[k] - time[k - 1], acceleration[k]);
    for (; next < measurements.size() && measurements[next].tick == k; ++next) {
      const Measurement& m = measurements[next];
      if (m.row == 0) filter.updatePosition(m.value, m.variance);
      else filter.updateVelocity(m.value, m.variance);
    }
  }

  const int n = 2 * (N + 1);
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
  const Eigen::Matrix2d P0inv = Eigen::Vector2d(1.0 / var_p0, 1.0 / var_v0).asDiagonal();
  normal.block<2, 2>(0, 0) += P0inv;
  rhs.block<2, 3>(0, 0) += P0inv * (Eigen::Matrix<double, 2, 3>() << p0.transpose(), v0.transpose()).finished();
  for (int k = 1; k <= N; ++k) {
    const double dt = time[k] - time[k - 1];
    Eigen::Matrix<double, 2, 4> A;  // residual = A [x_{k-1}; x_k]
    A << -Eigen::Matrix2d{{1.0, dt}, {0.0, 1.0}}, Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d Qinv = (q * Eigen::Matrix2d{{dt * dt * dt / 3, dt * dt / 2}, {dt * dt / 2, dt}}).inverse();
    normal.block<4, 4>(2 * (k - 1), 2 * (k - 1)) += A.transpose() * Qinv * A;
    const Eigen::Matrix<double, 2, 3> input = Eigen::Vector2d(dt * dt / 2, dt) * acceleration[k].transpose();
    rhs.block<4, 3>(2 * (k - 1), 0) += A.transpose() * Qinv * input;
  }
  for (const Measurement& m : measurements) {
    normal(2 * m.tick + m.row, 2 * m.tick + m.row) += 1.0 / m.variance;
    rhs.row(2 * m.tick + m.row) += m.value.transpose() / m.variance;
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
  const Eigen::MatrixXd solution = ldlt.solve(rhs);
  const Eigen::MatrixXd covariance = ldlt.solve(Eigen::MatrixXd::Identity(n, n));

  EXPECT_LT((filter.state() - solution.bottomRows<2>()).cwiseAbs().maxCoeff(), 1e-9);
  const Eigen::Matrix2d batch_covariance = covariance.bottomRightCorner<2, 2>();
  EXPECT_LT(((filter.covariance() - batch_covariance).array() / batch_covariance.array().abs()).abs().maxCoeff(), 1e-9);
}

// A truth moving with acceleration, its noisy kinematic velocity every tick and
// noisy positions every `packet_ticks` ticks.
struct Scenario {
  double dt = 1.0 / 1500.0;
  int ticks = 1500;
  int packet_ticks = 3;  // 2 ms packets (facts)
  std::vector<Eigen::Vector3d> velocity;  // measured, per tick
  std::vector<Eigen::Vector3d> position;  // measured, per tick (used at packet ticks)
  static Eigen::Vector3d truePosition(double t) {
    return {0.1 * std::sin(6.0 * t), 0.05 * std::sin(8.0 * t), 0.9 + 0.01 * std::sin(10.0 * t)};
  }
  static Eigen::Vector3d trueVelocity(double t) {
    return {0.6 * std::cos(6.0 * t), 0.4 * std::cos(8.0 * t), 0.1 * std::cos(10.0 * t)};
  }
  static Eigen::Vector3d trueAcceleration(double t) {
    return {-3.6 * std::sin(6.0 * t), -3.2 * std::sin(8.0 * t), -1.0 * std::sin(10.0 * t)};
  }
  explicit Scenario(double capture_offset = 0.0) {
    std::mt19937 rng(11);
    std::normal_distribution<double> normal(0.0, 1.0);
    auto noise = [&](double sigma) { return Eigen::Vector3d(sigma * normal(rng), sigma * normal(rng), sigma * normal(rng)); };
    for (int k = 0; k <= ticks; ++k) {
      velocity.push_back(trueVelocity(k * dt) + noise(0.05));
      position.push_back(truePosition(k * dt + capture_offset * dt) + noise(0.002));
    }
  }
};

constexpr double kVelocityVariance = 0.05 * 0.05;
constexpr double kPositionVariance = 0.002 * 0.002;

// Latency L ticks: the packet captured at tick k is fused at tick k + L with
// capture time t_k. Must equal fusing it at tick k (capture on a tick: exact),
// the re-filtered ticks predicting with the accelerations they recorded.
TEST(DelayedBaseFilter, DelayedPacketEqualsUndelayedOnTheTickGrid) {
  const Scenario s;
  for (int latency : {0, 1, 6, 20}) {
    DelayedBaseFilter undelayed(10.0, 96), delayed(10.0, 96);
    for (DelayedBaseFilter* f : {&undelayed, &delayed})
      f->reset(0.0, Eigen::Vector3d(0, 0, 0.9), Eigen::Vector3d::Zero(), 1.0, 0.01, Eigen::Matrix3d::Identity());
    std::vector<Eigen::Matrix<double, 2, 3>> undelayed_history(s.ticks + 1);
    double worst = 0.0;
    int compared = 0;
    for (int k = 1; k <= s.ticks; ++k) {
      const double t = k * s.dt;
      const Eigen::Vector3d acceleration = Scenario::trueAcceleration(t - 0.5 * s.dt);  // over the interval
      for (DelayedBaseFilter* f : {&undelayed, &delayed})
        f->advance(t, acceleration, s.velocity[k], kVelocityVariance, Eigen::Matrix3d::Identity());
      if (k % s.packet_ticks == 0) {
        const PositionMeasurement m{s.position[k], kPositionVariance};
        ASSERT_TRUE(undelayed.correct(t, std::span(&m, 1)));
      }
      undelayed_history[k] = undelayed.current().state();
      const int captured = k - latency;
      if (captured > 0 && captured % s.packet_ticks == 0) {
        const PositionMeasurement m{s.position[captured], kPositionVariance};
        ASSERT_TRUE(delayed.correct(captured * s.dt, std::span(&m, 1)));
        // The re-filtered capture tick equals what the undelayed filter had then.
        const DelayedBaseFilter::Tick* then = delayed.tickFor(captured * s.dt);
        ASSERT_NE(then, nullptr);
        worst = std::max(worst, (then->filter.state() - undelayed_history[captured]).cwiseAbs().maxCoeff());
        ++compared;
      }
    }
    EXPECT_GT(compared, 400);
    EXPECT_LT(worst, 1e-12) << "latency " << latency;
  }
}

// Capture between ticks (offset 0.4 tick): the reference filter predicts to
// the capture time, fuses there and predicts on (exact timing). The snapped,
// velocity-shifted fusion stays within the documented tolerance.
TEST(DelayedBaseFilter, OffGridCaptureWithinTolerance) {
  const double offset = 0.4;  // of a tick, < 0.5: snapped back to tick k
  const Scenario s(offset);
  const int latency = 6;
  DelayedBaseFilter delayed(10.0, 96);
  delayed.reset(0.0, Scenario::truePosition(0.0), Eigen::Vector3d::Zero(), 1e-4, 0.01, Eigen::Matrix3d::Identity());
  BaseKalmanFilter exact(10.0);
  exact.reset(Scenario::truePosition(0.0), Eigen::Vector3d::Zero(), 1e-4, 0.01);
  std::vector<Eigen::Matrix<double, 2, 3>> exact_history(s.ticks + 1);
  double worst = 0.0, worst_truth = 0.0;
  for (int k = 1; k <= s.ticks; ++k) {
    const double t = k * s.dt;
    // Exact: the capture at t_{k-1} + offset dt lies inside (t_{k-1}, t_k).
    if ((k - 1) % s.packet_ticks == 0 && k > 1) {
      exact.predict(offset * s.dt);
      exact.updatePosition(s.position[k - 1], kPositionVariance);
      exact.predict((1.0 - offset) * s.dt);
    } else {
      exact.predict(s.dt);
    }
    exact.updateVelocity(s.velocity[k], kVelocityVariance);
    exact_history[k] = exact.state();

    delayed.advance(t, Eigen::Vector3d::Zero(), s.velocity[k], kVelocityVariance, Eigen::Matrix3d::Identity());
    const int captured = k - latency;
    if (captured > 0 && captured % s.packet_ticks == 0) {
      const PositionMeasurement m{s.position[captured], kPositionVariance};
      ASSERT_TRUE(delayed.correct((captured + offset) * s.dt, std::span(&m, 1)));
      // One tick after the capture both filters hold the same packets.
      if (captured > 300) {
        const DelayedBaseFilter::Tick* after = delayed.tickFor((captured + 1) * s.dt);
        const Eigen::Vector3d exact_position = exact_history[captured + 1].row(0).transpose();
        worst = std::max(worst, (after->filter.position() - exact_position).norm());
        worst_truth = std::max(worst_truth, (exact_position - Scenario::truePosition((captured + 1) * s.dt)).norm());
      }
    }
  }
  // Documented bound (delayed_base_filter.hpp): a dt_snap^2 / 2 plus the gain
  // computed at t_j instead of t_c; 1e-5 m = 1/200 of the MoCap accuracy.
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(worst_truth, 10 * worst);  // far below the estimation error itself
}

TEST(DelayedBaseFilter, PacketOlderThanHistoryChangesNothing) {
  DelayedBaseFilter filter(10.0, 8);
  filter.reset(0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1.0, 1.0, Eigen::Matrix3d::Identity());
  for (int k = 1; k <= 20; ++k) filter.advance(k * 0.001, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.01, Eigen::Matrix3d::Identity());
  const auto before = filter.current().state();
  const PositionMeasurement m{Eigen::Vector3d(1, 1, 1), 1e-6};
  EXPECT_FALSE(filter.correct(0.005, std::span(&m, 1)));  // oldest kept tick is 0.013 s
  EXPECT_EQ(filter.current().state(), before);
  EXPECT_EQ(filter.size(), 8);
  EXPECT_TRUE(filter.correct(0.0131, std::span(&m, 1)));
  EXPECT_NE(filter.current().state(), before);
}

}  // namespace
}  // namespace pab::estimation
