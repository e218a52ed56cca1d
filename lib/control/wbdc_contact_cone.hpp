#pragma once
// The unilateral rows U w >= u of one contact (paper Eq. 9, "U F >= 0" with a
// polyhedral friction cone), plus the normal-force upper bound, for a
// world-aligned contact reaction w.

#include <Eigen/Core>

#include "control/wbdc_params.hpp"

namespace pab::control {

// Rows per contact: point 5 pyramid + 1 bound; surface 17 cone + 1 bound.
constexpr int kPointContactRows = 6;
constexpr int kSurfaceContactRows = 18;
inline int contact_variables(ContactType type) { return type == ContactType::kPoint ? 3 : 6; }
inline int contact_rows(ContactType type) {
  return type == ContactType::kPoint ? kPointContactRows : kSurfaceContactRows;
}

// Writes the rows into U (contact_rows x contact_variables) and u. R is the
// contact frame's rotation in the world (its z axis is the surface normal);
// mu the pyramid's friction coefficient.
void contact_cone(ContactType type, const Eigen::Matrix3d& R, const WbdcParams& params, double mu,
                  double max_normal_force, Eigen::Ref<Eigen::MatrixXd> U,
                  Eigen::Ref<Eigen::VectorXd> u);

}  // namespace pab::control
