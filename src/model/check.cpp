// SPDX-License-Identifier: MIT
// Cross-key physical consistency checks of a model.
#include "seacable/model/check.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <map>

#include "number_text.hpp"
#include "seacable/model/sea_check.hpp"
#include "seacable/model/spelling.hpp"

namespace seacable::model {
namespace {

using detail::number_text;

std::string vector_text(const Eigen::Vector3d& v) {
  return "[" + number_text(v.x()) + ", " + number_text(v.y()) + ", " + number_text(v.z()) + "]";
}

std::string list_text(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    out += (i ? ", " : "") + number_text(v[i]);
  return out + "]";
}

std::string pairs_text(const std::vector<StrainTension>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    out += (i ? ", [" : "[") + number_text(v[i][0]) + ", " + number_text(v[i][1]) + "]";
  return out + "]";
}

std::string quoted(const std::string& s) {
  return "\"" + s + "\"";
}

std::string indexed(const std::string& list, std::size_t i, const std::string& key) {
  return list + "[" + std::to_string(i) + "]." + key;
}

class Checker {
 public:
  explicit Checker(const Model& m) : model_(m) {}

  std::vector<Finding> run() {
    unique_names();
    line_types();
    points();
    lines();
    buoys();
    bodies();
    current();
    simulation();
    sea_and_vessel();
    compensator();
    return std::move(findings_);
  }

 private:
  void add(std::string key, std::string value, std::string expected) {
    findings_.push_back({std::move(key), std::move(value), std::move(expected)});
  }

  template <class T>
  void unique_in(const std::vector<T>& items, const std::string& list) {
    std::map<std::string, std::size_t> first;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const auto [it, inserted] = first.emplace(items[i].name, i);
      if (!inserted)
        add(indexed(list, i, "name"), quoted(items[i].name),
            "a name not already used by " + list + "[" + std::to_string(it->second) + "]");
    }
  }

  void unique_names() {
    unique_in(model_.line_types, "line_types");
    unique_in(model_.points, "points");
    unique_in(model_.lines, "lines");
    unique_in(model_.buoys, "buoys");
    unique_in(model_.bodies, "bodies");
    for (std::size_t i = 0; i < model_.bodies.size(); ++i)
      unique_in(model_.bodies[i].connections, "bodies[" + std::to_string(i) + "].connections");
  }

  /// A line end: a point's name, or "body.connection".
  void end_reference(const std::string& key, const std::string& name) {
    if (name.empty() || model_.end_position(name)) return;
    std::vector<std::string> names;
    for (const auto& p : model_.points)
      names.push_back(p.name);
    for (const auto& b : model_.bodies)
      for (const auto& c : b.connections)
        names.push_back(b.name + "." + c.name);
    std::string expected =
        "the name of one of the points defined in the file, or \"body.connection\" of a body's connection";
    if (const auto guess = nearest(name, names)) expected += " (did you mean " + quoted(*guess) + "?)";
    add(key, quoted(name), expected);
  }

  template <class T>
  void reference(const std::string& key, const std::string& name, const std::vector<T>& items,
                 const std::string& what) {
    if (name.empty()) return;  // a missing name is the input schema's to report
    std::vector<std::string> names;
    for (const auto& x : items)
      names.push_back(x.name);
    for (const auto& n : names)
      if (n == name) return;
    std::string expected = "the name of one of the " + what + " defined in the file";
    if (const auto guess = nearest(name, names)) expected += " (did you mean " + quoted(*guess) + "?)";
    add(key, quoted(name), expected);
  }

  void line_types() {
    for (std::size_t i = 0; i < model_.line_types.size(); ++i) {
      const LineType& t = model_.line_types[i];
      const auto key = [&](const char* k) { return indexed("line_types", i, k); };
      const bool tabulated = !t.tension_strain.empty();
      if (tabulated && t.ea > 0.0)
        add(key("tension_strain"), pairs_text(t.tension_strain), "either ea or tension_strain, not both");
      if (!tabulated && !(t.ea > 0.0))
        add(key("ea"), "", "an axial stiffness: ea (N) or a tension_strain table");
      if (tabulated) tension_strain_table(t, key("tension_strain"));
      if (t.axial_damping_ratio && t.axial_damping > 0.0)
        add(key("axial_damping_ratio"), number_text(*t.axial_damping_ratio),
            "either axial_damping or axial_damping_ratio, not both");
    }
  }

  void tension_strain_table(const LineType& t, const std::string& key) {
    const auto& table = t.tension_strain;
    if (table.size() < 2) {
      add(key, pairs_text(table), "at least 2 (strain, tension) points");
      return;
    }
    if (table[0][0] != 0.0 || table[0][1] != 0.0)
      add(key + "[0]", "[" + number_text(table[0][0]) + ", " + number_text(table[0][1]) + "]",
          "the curve to start at [0, 0] (no tension without strain)");
    for (std::size_t j = 1; j < table.size(); ++j) {
      if (!(table[j][0] > table[j - 1][0]) || !(table[j][1] > table[j - 1][1]))
        add(key + "[" + std::to_string(j) + "]",
            "[" + number_text(table[j][0]) + ", " + number_text(table[j][1]) + "]",
            "strain and tension both greater than at the point before (a stiffness > 0)");
    }
  }

  void points() {
    const Environment& env = model_.environment;
    for (std::size_t i = 0; i < model_.points.size(); ++i) {
      const Point& p = model_.points[i];
      const auto key = [&](const char* k) { return indexed("points", i, k); };
      const double bed = env.seabed_z(p.position.x(), p.position.y());
      // A body resting exactly on the seabed (an anchor) is allowed; a tolerance absorbs rounding.
      if (p.position.z() < bed - 1e-9 * std::max(1.0, env.water_depth))
        add(key("position"), vector_text(p.position),
            "z >= " + number_text(bed) + " m: the seabed is there under (" + number_text(p.position.x()) +
                ", " + number_text(p.position.y()) + ")");
      if (p.kind == PointKind::free && !(p.mass > 0.0))
        add(key("mass"), p.mass == 0.0 ? "" : number_text(p.mass), "a mass > 0 kg for a free body");
      if (p.kind != PointKind::free && (p.mass != 0.0 || p.volume != 0.0))
        add(key(p.mass != 0.0 ? "mass" : "volume"), number_text(p.mass != 0.0 ? p.mass : p.volume),
            "no body properties on a fixed or prescribed point (only kind = \"free\" points move by their "
            "loads)");
      if (p.motion && p.kind != PointKind::prescribed)
        add(key("motion"), "", "motion only on a point of kind = \"prescribed\"");
      if (p.kind == PointKind::free && !connected(p.name))
        add(key("name"), quoted(p.name),
            "a free body attached to at least one line (it would fall unrestrained)");
    }
  }

  /// True also when some line end names no point: that is reported on the line, and the body it was
  /// meant for would be reported a second time as unattached.
  [[nodiscard]] bool connected(const std::string& point) const {
    for (const auto& l : model_.lines)
      if (l.end_a == point || l.end_b == point || !model_.end_position(l.end_a) ||
          !model_.end_position(l.end_b))
        return true;
    return false;
  }

  void lines() {
    for (std::size_t i = 0; i < model_.lines.size(); ++i) {
      const Line& l = model_.lines[i];
      const auto key = [&](const char* k) { return indexed("lines", i, k); };
      reference(key("line_type"), l.line_type, model_.line_types, "line types");
      end_reference(key("end_a"), l.end_a);
      end_reference(key("end_b"), l.end_b);
      if (!l.end_a.empty() && l.end_a == l.end_b)
        add(key("end_b"), quoted(l.end_b), "a point other than end_a");
      if (l.payout) payout(l, i);
      if (l.winch) winch(l, i);
      if (!l.drum.empty()) drum(l, i);
      const LineType* type = model_.find_line_type(l.line_type);
      const auto a = model_.end_position(l.end_a);
      const auto b = model_.end_position(l.end_b);
      if (type == nullptr || !a || !b || !(l.length > 0.0)) continue;
      const double span = (*b - *a).norm();
      const double strain = type->breaking_strain();
      if (strain > 0.0 && span > l.length * (1.0 + strain))
        add(key("length"), number_text(l.length),
            ">= " + number_text(span / (1.0 + strain)) + " m: the end points are " + number_text(span) +
                " m apart and the line breaks at strain " + number_text(strain));
    }
  }

  void payout(const Line& l, std::size_t i) {
    const Payout& p = *l.payout;
    const auto key = [&](const char* k) { return indexed("lines", i, k); };
    if (const Point* b = model_.find_point(l.end_b); b != nullptr && b->kind == PointKind::free)
      add(key("end_b"), quoted(l.end_b),
          "a fixed or prescribed point at end B, where the winch of lines[" + std::to_string(i) +
              "].payout is");
    if (model_.find_connection(l.end_b).second != nullptr)
      add(key("end_b"), quoted(l.end_b),
          "a fixed or prescribed point at end B, where the winch of lines[" + std::to_string(i) +
              "].payout is (a body connection goes at end A)");
    for (std::size_t j = 1; j < p.speed_history.size(); ++j)
      if (!(p.speed_history[j][0] > p.speed_history[j - 1][0]))
        add(key("payout.speed_history") + "[" + std::to_string(j) + "]", number_text(p.speed_history[j][0]),
            "a time later than the point before (" + number_text(p.speed_history[j - 1][0]) + " s)");
    for (const auto& b : model_.buoys)
      if (b.line == l.name)
        add(key("payout"), "", "no buoys on a line with a winch (" + quoted(b.name) + " is on it)");
  }

  void winch(const Line& l, std::size_t i) {
    const Winch& w = *l.winch;
    const auto key = [&](const char* k) { return indexed("lines", i, k); };
    if (l.payout) add(key("winch"), "", "either [lines.payout] or [lines.winch], not both");
    if (const Point* b = model_.find_point(l.end_b); b != nullptr && b->kind == PointKind::free)
      add(key("end_b"), quoted(l.end_b),
          "a fixed or prescribed point at end B, where the winch of lines[" + std::to_string(i) +
              "].winch is");
    if (model_.find_connection(l.end_b).second != nullptr)
      add(key("end_b"), quoted(l.end_b),
          "a fixed or prescribed point at end B, where the winch of lines[" + std::to_string(i) +
              "].winch is (a body connection goes at end A)");
    if (w.control == WinchControl::length && !w.target_length)
      add(key("winch.target_length"), "", "a target length for control = \"length\"");
    if (w.control == WinchControl::tension && !w.tension)
      add(key("winch.tension"), "", "a set tension for control = \"tension\"");
    if (w.control == WinchControl::active && !w.controller)
      add(key("winch.control"), "\"active\"", "a [lines.winch.controller] for control = \"active\"");
    if (w.controller && w.controller->law == ControlLaw::lqr &&
        !(w.controller->model_a > 0.0 && w.controller->model_b >= 0.0))
      add(key("winch.controller.law"), "\"lqr\"", "model_a and model_b for law = \"lqr\"");
    if (w.control == WinchControl::length && !(std::abs(w.speed) > 0.0))
      add(key("winch.speed"), number_text(w.speed), "a non-zero approach speed for control = \"length\"");
    for (const auto& b : model_.buoys)
      if (b.line == l.name)
        add(key("winch"), "", "no buoys on a line with a winch (" + quoted(b.name) + " is on it)");
  }

  /// A line spooled on another line's drum: that line has the [lines.winch], this one only its end B.
  void drum(const Line& l, std::size_t i) {
    const auto key = [&](const char* k) { return indexed("lines", i, k); };
    const Line* owner = model_.find_line(l.drum);
    if (owner == nullptr) {
      reference(key("drum"), l.drum, model_.lines, "lines");
    } else if (owner == &l) {
      add(key("drum"), quoted(l.drum), "another line's name (the line with the [lines.winch])");
    } else if (!owner->winch || !owner->drum.empty()) {
      add(key("drum"), quoted(l.drum), "the name of a line with a [lines.winch] of its own");
    }
    if (l.payout || l.winch)
      add(key("drum"), quoted(l.drum),
          "no [lines.payout] or [lines.winch] on a line spooled on another's drum");
    if (const Point* b = model_.find_point(l.end_b); b != nullptr && b->kind == PointKind::free)
      add(key("end_b"), quoted(l.end_b), "a fixed or prescribed point at end B, where the drum is");
    if (model_.find_connection(l.end_b).second != nullptr)
      add(key("end_b"), quoted(l.end_b),
          "a fixed or prescribed point at end B, where the drum is (a body connection goes at end A)");
    if (model_.compensator && model_.compensator->line == l.name)
      add(key("drum"), quoted(l.drum), "a line of its own drum for the compensator's line");
    for (const auto& b : model_.buoys)
      if (b.line == l.name)
        add(key("drum"), quoted(l.drum), "no buoys on a line with a winch (" + quoted(b.name) + " is on it)");
  }

  void compensator() {
    if (!model_.compensator) return;
    const Compensator& c = *model_.compensator;
    reference("compensator.line", c.line, model_.lines, "lines");
    const Line* l = model_.find_line(c.line);
    if (l == nullptr) return;
    // With a [lines.winch] (passive plus active) the stroke and the drum's payout add; a prescribed payout
    // would need the same sum of lengths and is not combined.
    if (l->payout)
      add("compensator.line", quoted(c.line),
          "a line without [lines.payout] (a compensator combines with a [lines.winch] only)");
    if (const Point* b = model_.find_point(l->end_b); b != nullptr && b->kind == PointKind::free)
      add("compensator.line", quoted(c.line), "a line whose end B is a fixed or prescribed point");
    for (const auto& b : model_.buoys)
      if (b.line == l->name)
        add("compensator.line", quoted(c.line), "a line without buoys (" + quoted(b.name) + " is on it)");
  }

  void buoys() {
    for (std::size_t i = 0; i < model_.buoys.size(); ++i) {
      const Buoy& b = model_.buoys[i];
      reference(indexed("buoys", i, "line"), b.line, model_.lines, "lines");
      if (const Line* l = model_.find_line(b.line); l != nullptr && !(b.arc_length < l->length))
        add(indexed("buoys", i, "arc_length"), number_text(b.arc_length),
            "< " + number_text(l->length) + " m, the length of line " + quoted(l->name));
    }
  }

  void bodies() {
    for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
      const Body& b = model_.bodies[i];
      const auto key = [&](const char* k) { return indexed("bodies", i, k); };
      if (b.name.find('.') != std::string::npos)
        add(key("name"), quoted(b.name), "a name without \".\" (it separates body and connection)");
      for (std::size_t j = 0; j < b.connections.size(); ++j)
        if (b.connections[j].name.find('.') != std::string::npos)
          add(key("connections") + "[" + std::to_string(j) + "].name", quoted(b.connections[j].name),
              "a name without \".\"");
      if (b.motion && b.kind != BodyKind::prescribed)
        add(key("motion"), "", "motion only on a body of kind = \"prescribed\"");
      if (b.kind != BodyKind::free) continue;
      if (!(b.mass > 0.0))
        add(key("mass"), b.mass == 0.0 ? "" : number_text(b.mass), "a mass > 0 kg for a free body");
      inertia(b, key("inertia"));
      symmetric_list(b.added_mass, key("added_mass"), 6, "6 values (the diagonal) or 36 (row by row)", true);
      for (const auto* list : {&b.linear_damping, &b.quadratic_damping}) {
        const char* name = list == &b.linear_damping ? "linear_damping" : "quadratic_damping";
        if (!list->empty() && list->size() != 6)
          add(key(name), list_text(*list), "6 values, one per body axis");
        for (const double v : *list)
          if (!(v >= 0.0)) add(key(name), list_text(*list), "values >= 0 (damping takes energy out)");
      }
      bool attached = false;
      for (const auto& l : model_.lines)
        for (const auto* end : {&l.end_a, &l.end_b})
          attached |= model_.find_connection(*end).first == &b;
      if (!attached)
        add(key("name"), quoted(b.name),
            "a free body attached to at least one line (it would fall unrestrained)");
    }
  }

  /// 3 (diagonal) or 9 values of a symmetric positive definite inertia tensor.
  void inertia(const Body& b, const std::string& key) {
    const auto& v = b.inertia;
    if (v.size() != 3 && v.size() != 9) {
      add(key, list_text(v), "3 values (the diagonal) or 9 (row by row) of the inertia tensor about the CoG");
      return;
    }
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    if (v.size() == 3)
      m.diagonal() << v[0], v[1], v[2];
    else
      m = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v.data());
    if (!m.isApprox(m.transpose(), 1e-12) || !(m.eigenvalues().real().minCoeff() > 0.0))
      add(key, list_text(v), "a symmetric positive definite tensor (kg m^2)");
  }

  /// A symmetric matrix given as its diagonal (n values) or in full (n x n), positive semi-definite.
  void symmetric_list(const std::vector<double>& v, const std::string& key, std::size_t n,
                      const std::string& sizes, bool semi_definite) {
    if (v.empty()) return;
    if (v.size() != n && v.size() != n * n) {
      add(key, list_text(v), sizes);
      return;
    }
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t c = 0; c < n; ++c)
        if (v.size() == n * n || r == c)
          m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = v.size() == n ? v[r] : v[r * n + c];
    const double floor = semi_definite ? -1e-9 * m.cwiseAbs().maxCoeff() : 0.0;
    if (!m.isApprox(m.transpose(), 1e-12) ||
        !(m.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff() >= floor))
      add(key, list_text(v), "a symmetric positive semi-definite matrix");
  }

  void current() {
    const Current& c = model_.environment.current;
    if (c.profile != CurrentProfile::table) return;
    if (c.depths.empty()) add("current.depths", "", "a list of depths for profile = \"table\"");
    if (c.depths.size() != c.speeds.size())
      add("current.speeds", list_text(c.speeds),
          "as many speeds as depths (" + std::to_string(c.depths.size()) + ")");
    for (std::size_t j = 1; j < c.depths.size(); ++j)
      if (!(c.depths[j] > c.depths[j - 1]))
        add("current.depths[" + std::to_string(j) + "]", number_text(c.depths[j]),
            "a depth greater than the one before (" + number_text(c.depths[j - 1]) + " m)");
  }

  void sea_and_vessel() {
    if (model_.sea)
      for (auto& f : check(*model_.sea, "sea"))
        findings_.push_back(std::move(f));
    if (!model_.vessel) return;
    const Vessel& v = *model_.vessel;
    for (auto& f : check(v, "vessel"))
      findings_.push_back(std::move(f));
    reference("vessel.point", v.point, model_.points, "points");
    if (const Point* p = model_.find_point(v.point)) {
      if (p->kind != PointKind::prescribed)
        add("vessel.point", quoted(v.point), "a prescribed point (the vessel moves it)");
      if (p->motion)
        add("vessel.point", quoted(v.point), "a point without its own [points.motion]: the vessel moves it");
    }
    if (!v.rao_file.empty() && !model_.sea)
      add("vessel.rao_file", quoted(v.rao_file), "a [sea] for the RAOs to respond to");
  }

  void simulation() {
    const SimulationSettings& s = model_.simulation;
    if (!(s.duration > 0.0)) return;  // the schema has reported it
    if (s.time_step && *s.time_step > s.duration)
      add("simulation.time_step", number_text(*s.time_step),
          "a time step <= simulation.duration (" + number_text(s.duration) + " s)");
    if (s.statistics_start && *s.statistics_start >= s.duration)
      add("simulation.statistics_start", number_text(*s.statistics_start),
          "a time < simulation.duration (" + number_text(s.duration) + " s), so that some record is left");
    if (s.ramp > s.duration)
      add("simulation.ramp", number_text(s.ramp),
          "a ramp <= simulation.duration (" + number_text(s.duration) + " s)");
    if (s.output_interval > s.duration)
      add("simulation.output_interval", number_text(s.output_interval),
          "an interval <= simulation.duration (" + number_text(s.duration) + " s)");
  }

  const Model& model_;
  std::vector<Finding> findings_;
};

}  // namespace

std::vector<Finding> check(const Model& model) {
  return Checker(model).run();
}

}  // namespace seacable::model
