// A project outside PAB: loads a URDF through the installed library and
// solves a one-variable QP, to prove headers, libraries and config fit.
#include <cstdio>

#include <Eigen/Core>

#include "model/dynamics.hpp"
#include "qp/goldfarb_idnani.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto model = pab::model::loadUrdf(argv[1]);
  std::printf("mass %.4f kg, nv %d\n", pab::model::totalMass(model), static_cast<int>(model.nv));

  // min 1/2 x^2 - x  s.t.  x >= 2  ->  x = 2
  pab::qp::GoldfarbIdnaniSolver solver({1, 0, 1});
  Eigen::MatrixXd G(1, 1), CE(0, 1), CI(1, 1);
  Eigen::VectorXd g(1), ce(0), ci(1);
  G << 1;
  g << -1;
  CI << 1;
  ci << 2;
  const auto result = solver.solve(G, g, CE, ce, CI, ci);
  if (!result.solution) return 1;
  std::printf("qp x %.3f\n", result.solution->x()(0));
  return 0;
}
