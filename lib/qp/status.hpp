#pragma once
// Outcome of a QP solve. Only kOptimal comes with a solution; every other
// status says why there is none.

#include <cstdint>

namespace pab::qp {

enum class Status : std::uint8_t {
  kOptimal,              // KKT point found; the solution is valid
  kInfeasible,           // the constraints admit no point (or are inconsistent)
  kMaxIterations,        // the active-set iteration limit was reached
  kNotPositiveDefinite,  // the Hessian failed the Cholesky factorisation
  kNotSymmetric,         // the Hessian is not symmetric
  kSizeMismatch,         // dimensions disagree or exceed the solver's capacity
  kNonFinite,            // NaN or infinity in the problem data
  kInaccurate,           // a KKT point was reached, but its stationarity residual is too
                         // large to trust (an ill-conditioned Hessian)
};

constexpr const char* to_string(Status status) {
  switch (status) {
    case Status::kOptimal: return "optimal";
    case Status::kInfeasible: return "infeasible";
    case Status::kMaxIterations: return "max iterations";
    case Status::kNotPositiveDefinite: return "hessian not positive definite";
    case Status::kNotSymmetric: return "hessian not symmetric";
    case Status::kSizeMismatch: return "size mismatch";
    case Status::kNonFinite: return "non-finite data";
    case Status::kInaccurate: return "inaccurate (ill-conditioned hessian)";
  }
  return "unknown";
}

}  // namespace pab::qp
