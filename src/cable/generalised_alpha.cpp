// SPDX-License-Identifier: MIT
// The implicit scheme: generalised-alpha with Newton iterations.
#include <cmath>
#include <stdexcept>

#include "seacable/cable/integrator.hpp"

namespace seacable::cable {

GeneralisedAlpha::GeneralisedAlpha(const CableSystem& system, double rho_infinity, double tolerance,
                                   int max_iterations)
    : alpha_m_((2.0 * rho_infinity - 1.0) / (rho_infinity + 1.0)),
      alpha_f_(rho_infinity / (rho_infinity + 1.0)),
      gamma_(0.5 - alpha_m_ + alpha_f_),
      beta_(0.25 * (1.0 - alpha_m_ + alpha_f_) * (1.0 - alpha_m_ + alpha_f_)),
      tolerance_(tolerance),
      max_iterations_(max_iterations),
      solver_(system.free_count(), system.edges()) {
  jacobian_.resize(system.free_count(), system.edges());
  const int n = system.free_count();
  for (auto* m : {&a_next_, &x_next_, &v_next_, &x_mid_, &v_mid_, &residual_})
    m->resize(3, n);
}

void GeneralisedAlpha::step(CableSystem& system, MotionState& s, double dt, Loads& loads) {
  // model::check refuses a free body with the implicit scheme; this guards models built in code.
  if (system.has_free_bodies())
    throw std::invalid_argument(
        "implicit scheme: free rigid bodies are not coupled yet; use the explicit one");
  const int n = system.free_count();
  const double t_mid = s.t + (1.0 - alpha_f_) * dt;
  a_next_ = s.a;  // predictor: constant acceleration
  double correction = 0.0;
  for (int it = 1; it <= max_iterations_; ++it) {
    x_next_ = s.x + dt * s.v + dt * dt * ((0.5 - beta_) * s.a + beta_ * a_next_);
    v_next_ = s.v + dt * ((1.0 - gamma_) * s.a + gamma_ * a_next_);
    x_mid_ = (1.0 - alpha_f_) * x_next_ + alpha_f_ * s.x;
    v_mid_ = (1.0 - alpha_f_) * v_next_ + alpha_f_ * s.v;
    system.evaluate(t_mid, x_mid_, v_mid_, true, loads);
    // Residual of (1 - am) M a_{n+1} + am M a_n = F(t_mid, x_mid, v_mid), and its Jacobian in a_{n+1}.
    const double ck = (1.0 - alpha_f_) * beta_ * dt * dt, cc = (1.0 - alpha_f_) * gamma_ * dt;
    for (int f = 0; f < n; ++f) {
      const auto& m = loads.mass[static_cast<std::size_t>(f)];
      residual_.col(f) = loads.force.col(f) - m * ((1.0 - alpha_m_) * a_next_.col(f) + alpha_m_ * s.a.col(f));
      jacobian_.diagonal[static_cast<std::size_t>(f)] =
          (1.0 - alpha_m_) * m + cc * loads.damping.diagonal[static_cast<std::size_t>(f)] +
          ck * loads.stiffness.diagonal[static_cast<std::size_t>(f)];
    }
    for (std::size_t e = 0; e < jacobian_.coupling.size(); ++e)
      jacobian_.coupling[e] = cc * loads.damping.coupling[e] + ck * loads.stiffness.coupling[e];
    // The Newton matrix need not be positive definite (a compressed beam's geometric stiffness can outweigh
    // its mass term), only nonsingular; a singular one fails the step, which the run loop then splits.
    if (solver_.factorize(jacobian_).singular)
      throw DivergenceError("implicit step: singular Newton matrix", s.t, correction);
    solver_.solve(residual_);  // residual_ now holds the correction of a_{n+1}
    a_next_ += residual_;
    // Converged when the position correction it implies is below tolerance (metres).
    correction = beta_ * dt * dt * residual_.cwiseAbs().maxCoeff();
    if (!std::isfinite(correction)) break;
    if (correction < tolerance_) {
      last_iterations_ = it;
      s.x = s.x + dt * s.v + dt * dt * ((0.5 - beta_) * s.a + beta_ * a_next_);
      s.v = s.v + dt * ((1.0 - gamma_) * s.a + gamma_ * a_next_);
      s.a = a_next_;
      s.t += dt;
      system.tensions(s.t, s.x, s.v, loads.tension);  // report the end of the step, not its alpha point
      return;
    }
  }
  throw DivergenceError("implicit step did not converge", s.t, correction);
}

}  // namespace seacable::cable
