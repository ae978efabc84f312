// SPDX-License-Identifier: MIT
// NLopt's C++ interface around one start. NLopt works in u = (x - low) / scale, so that xtol_rel and the
// first steps mean the same for a buoyancy in N and an arc length in m.
#include "nlopt_setup.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

namespace seacable::optimize::detail {
namespace {

double scale_of(const Variable& v) {
  return std::isfinite(v.scale) && v.scale > 0 ? v.scale : v.high - v.low;
}

std::vector<double> to_x(const Problem& p, const double* u) {
  std::vector<double> x(p.variables.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& v = p.variables[i];
    x[i] = std::clamp(v.low + u[i] * scale_of(v), v.low, v.high);
  }
  return x;
}

/// The objective and constraints of one start, with the last answer kept: NLopt asks for the
/// constraints at the point whose objective it has just asked for, and one evaluation gives both.
struct Callbacks {
  const Problem* problem;
  const Ask* ask;
  std::vector<double> last_x;
  Answer last;
  bool have = false;

  const Answer& at(unsigned n, const double* u) {
    const auto x = to_x(*problem, u);
    if (!have || x != last_x || n != last_x.size()) {
      last = (*ask)(x);
      last_x = x;
      have = true;
    }
    if (last.stop) throw nlopt::forced_stop();
    return last;
  }
};

double objective(unsigned n, const double* u, double*, void* data) {
  return static_cast<Callbacks*>(data)->at(n, u).objective;
}

void constraints(unsigned m, double* result, unsigned n, const double* u, double*, void* data) {
  const auto& a = static_cast<Callbacks*>(data)->at(n, u);
  for (unsigned k = 0; k < m; ++k)
    result[k] = a.constraints.at(k);
}

void stopping(nlopt::opt& opt, const Stopping& s) {
  if (s.xtol_rel > 0) opt.set_xtol_rel(s.xtol_rel);
  if (s.ftol_rel > 0) opt.set_ftol_rel(s.ftol_rel);
}

}  // namespace

std::string optimise_from(const Problem& p, const std::vector<double>& x0, unsigned long seed,
                          const Ask& ask) {
  // NLopt's generator is seeded here, in the start's turn: the starts never draw at the same time.
  nlopt::srand(seed);
  const auto n = static_cast<unsigned>(p.variables.size());
  nlopt::opt opt(static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(p.algorithm.c_str())), n);
  std::vector<double> lower(n, 0.0), upper(n), step(n, 0.1), u(n);
  for (unsigned i = 0; i < n; ++i) {
    const auto& v = p.variables[i];
    upper[i] = (v.high - v.low) / scale_of(v);
    u[i] = std::clamp((x0[i] - v.low) / scale_of(v), 0.0, upper[i]);
    step[i] = std::min(0.1, upper[i]);
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_maxeval(static_cast<int>(p.stopping.max_evaluations));
  if (p.stopping.max_time > 0) opt.set_maxtime(p.stopping.max_time);
  stopping(opt, p.stopping);
  if (!p.local_algorithm.empty()) {
    nlopt::opt local(static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(p.local_algorithm.c_str())),
                     n);
    stopping(local, p.stopping);
    local.set_initial_step(step);
    opt.set_local_optimizer(local);
  }
  Callbacks callbacks{&p, &ask, {}, {}, false};
  opt.set_min_objective(objective, &callbacks);
  if (!p.constraints.empty())
    opt.add_inequality_mconstraint(constraints, &callbacks, std::vector<double>(p.constraints.size(), 1e-9));
  // Only derivative-free local algorithms take a first step; the global ones ignore it.
  if (p.algorithm.rfind("LN_", 0) == 0) opt.set_initial_step(step);
  double f = 0;
  try {
    opt.optimize(u, f);
    return nlopt_result_to_string(static_cast<nlopt_result>(opt.last_optimize_result()));
  } catch (const nlopt::forced_stop&) {
    return "FORCED_STOP";
  } catch (const nlopt::roundoff_limited&) {
    return "ROUNDOFF_LIMITED";
  }
}

}  // namespace seacable::optimize::detail
