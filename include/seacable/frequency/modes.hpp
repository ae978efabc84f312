// SPDX-License-Identifier: MIT
// Natural frequencies and mode shapes of the linearised line: K phi = omega^2 M phi on the free nodes.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "seacable/frequency/linear_model.hpp"

namespace seacable::frequency {

struct Mode {
  int number = 0;            ///< 1 for the lowest mode of the model, whatever the selection
  double omega = 0.0;        ///< rad/s
  Eigen::Matrix3Xd shape;    ///< m: free-node displacements, mass-normalised (phi^T M phi = 1 kg)
  double axial_share = 0.0;  ///< -: share of the modal kinetic energy along the nodes' mean tangents
  /// -: 1 - axial_share, the share across the line
  [[nodiscard]] double transverse_share() const { return 1.0 - axial_share; }
};

/// Which modes: the lowest `count`, or (when `band` is set) all with band->first <= f <= band->second [Hz].
struct ModeSelection {
  int count = 10;
  std::optional<std::pair<double, double>> band{};
};

/// Solves the generalised symmetric eigenproblem (dense: Eigen's GeneralizedSelfAdjointEigenSolver, which
/// needs M positive definite, as the lumped mass always is). Modes of a negative eigenvalue (an unstable
/// equilibrium) are reported with omega < 0, the square root of its magnitude negated.
[[nodiscard]] std::vector<Mode> natural_modes(const LinearModel& model, const ModeSelection& selection = {});

}  // namespace seacable::frequency
