// SPDX-License-Identifier: MIT
// Consistency of the sea and vessel input: exclusive alternatives and required companions.
#include "seacable/model/sea_check.hpp"

#include <cmath>
#include <cstdio>

#include "number_text.hpp"

namespace seacable::model {
namespace {

using detail::number_text;

}  // namespace

std::vector<Finding> check(const Sea& sea, const std::string& prefix) {
  std::vector<Finding> out;
  const auto key = [&](const std::string& k) { return prefix + "." + k; };
  if (sea.spectrum && sea.regular_wave)
    out.push_back({key("regular_wave"), "",
                   "either [" + key("spectrum") + "] or [" + key("regular_wave") + "], not both"});
  if (sea.spectrum) {
    const WaveSpectrum& s = *sea.spectrum;
    const auto sk = [&](const std::string& k) { return key("spectrum." + k); };
    const int periods = (s.tp ? 1 : 0) + (s.tz ? 1 : 0) + (s.t1 ? 1 : 0);
    if (s.kind == SpectrumKind::table) {
      if (s.table.size() < 2)
        out.push_back({sk("table"), "", "at least 2 [omega, S] points for kind = \"table\""});
      for (std::size_t i = 1; i < s.table.size(); ++i)
        if (!(s.table[i][0] > s.table[i - 1][0]))
          out.push_back({sk("table[" + std::to_string(i) + "]"), number_text(s.table[i][0]),
                         "omega greater than at the point before"});
      if (!std::isnan(s.hs) || periods > 0 || s.gamma)
        out.push_back({sk("kind"), "\"table\"", "no hs, tp, tz, t1 or gamma with a tabulated spectrum"});
    } else {
      if (std::isnan(s.hs))
        out.push_back({sk("hs"), "", "a significant wave height (m) for a parametric spectrum"});
      if (!s.table.empty()) out.push_back({sk("table"), "", "a table only with kind = \"table\""});
      if (s.kind == SpectrumKind::torsethaugen && (!s.tp || periods != 1))
        out.push_back({sk("tp"), "", "tp (and no tz or t1) for the Torsethaugen spectrum"});
      else if (periods != 1)
        out.push_back({sk("tp"), "", "exactly one of tp, tz and t1"});
      if (s.gamma && s.kind != SpectrumKind::jonswap)
        out.push_back({sk("gamma"), number_text(*s.gamma), "gamma only with kind = \"jonswap\""});
    }
  }
  if (sea.kinematics_tolerance > 0.0 && sea.kinematics_tolerance < Sea::min_kinematics_tolerance)
    out.push_back({key("kinematics_tolerance"), number_text(sea.kinematics_tolerance),
                   "0 (every call exact) or at least " + number_text(Sea::min_kinematics_tolerance) +
                       " (the samples are kept in single precision)"});
  const WaveRealisation& r = sea.realisation;
  if (r.omega_min && r.omega_max && !(*r.omega_max > *r.omega_min))
    out.push_back({key("realisation.omega_max"), number_text(*r.omega_max),
                   "omega_max > omega_min (" + number_text(*r.omega_min) + " rad/s)"});
  return out;
}

std::vector<Finding> check(const Vessel& vessel, const std::string& prefix) {
  std::vector<Finding> out;
  if (vessel.rao_file.empty() == vessel.motion_file.empty())
    out.push_back({prefix + ".rao_file", vessel.rao_file.empty() ? "" : "\"" + vessel.rao_file + "\"",
                   "exactly one of rao_file and motion_file"});
  return out;
}

}  // namespace seacable::model
