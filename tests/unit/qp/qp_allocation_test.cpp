// solve() performs no heap allocation, for problems of any size up to the
// capacity and for every outcome.

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "qp/goldfarb_idnani.hpp"
#include "support/allocation_counter.hpp"
#include "unit/qp/random_qp.hpp"

namespace pab::qp {
namespace {

TEST(GoldfarbIdnaniAllocation, SolveNeverAllocates) {
  test::RandomQpGenerator gen(3);
  std::vector<test::RandomQp> problems;
  for (int k = 0; k < 30; ++k) {
    const int n = gen.uniform_int(1, 40);
    const int me = gen.uniform_int(0, std::min(10, n - 1));
    const int mi = gen.uniform_int(1, 60);
    problems.push_back(k % 3 == 0 ? gen.infeasible(n, me, mi) : gen.feasible(n, me, mi));
  }
  GoldfarbIdnaniSolver solver({40, 10, 60});
  // Blocks of larger matrices bind to the Ref arguments without a copy too.
  const Eigen::MatrixXd big_G = Eigen::MatrixXd::Identity(50, 50);
  const Eigen::VectorXd big_g = Eigen::VectorXd::Ones(50);
  int optimal = 0, infeasible = 0;
  long allocations = 0;
  {
    pab::test::AllocationCounter counter;
    for (const auto& qp : problems) {
      const Result r = solver.solve(qp.G, qp.g, qp.CE, qp.ce, qp.CI, qp.ci);
      optimal += r.optimal();
      infeasible += r.status == Status::kInfeasible;
    }
    const Result r = solver.solve(big_G.topLeftCorner(12, 12), big_g.head(12),
                                  big_G.block(0, 0, 3, 12), big_g.head(3),
                                  big_G.block(3, 0, 5, 12), big_g.segment(3, 5));
    optimal += r.optimal();
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(optimal, 21);
  EXPECT_EQ(infeasible, 10);
}

// The counter itself: it sees Eigen's allocations (std::malloc) and those of
// operator new, so a zero above means something.
TEST(GoldfarbIdnaniAllocation, CounterSeesEigenAndOperatorNew) {
  long eigen_allocations = 0, new_allocations = 0;
  {
    pab::test::AllocationCounter counter;
    Eigen::VectorXd v(100);
    v.setZero();
    eigen_allocations = counter.count();
  }
  {
    pab::test::AllocationCounter counter;
    auto p = std::make_unique<std::vector<double>>(10, 0.0);
    new_allocations = counter.count();
  }
  EXPECT_EQ(eigen_allocations, 1);
  EXPECT_EQ(new_allocations, 2);
}

}  // namespace
}  // namespace pab::qp
