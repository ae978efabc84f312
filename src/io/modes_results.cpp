// SPDX-License-Identifier: MIT
// Writing and reading back the natural modes.
#include "seacable/io/modes_results.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "seacable/io/hdf5/file.hpp"

namespace seacable::io {
namespace {

struct ModeRow {
  std::int64_t mode;
  double frequency, omega, period, axial_share, transverse_share;
};

hdf5::CompoundType<ModeRow> mode_type() {
  return hdf5::CompoundType<ModeRow>{}
      .add("mode", &ModeRow::mode)
      .add("frequency", &ModeRow::frequency, "Hz")
      .add("omega", &ModeRow::omega, "rad/s")
      .add("period", &ModeRow::period, "s")
      .add("axial_share", &ModeRow::axial_share, "1")
      .add("transverse_share", &ModeRow::transverse_share, "1");
}

std::vector<ModeRow> rows_of(const std::vector<frequency::Mode>& modes) {
  std::vector<ModeRow> rows;
  for (std::size_t j = 0; j < modes.size(); ++j) {
    const double w = modes[j].omega;
    rows.push_back({static_cast<std::int64_t>(modes[j].number), w / (2.0 * std::numbers::pi), w,
                    w > 0.0 ? 2.0 * std::numbers::pi / w : 0.0, modes[j].axial_share,
                    modes[j].transverse_share()});
  }
  return rows;
}

void print_rows(const std::vector<ModeRow>& rows, std::ostream& out) {
  out << "  mode   frequency Hz     period s   omega rad/s   axial %   transverse %\n";
  char line[128];
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "  %4lld %14.6g %12.6g %13.6g %9.1f %14.1f\n",
                  static_cast<long long>(r.mode), r.frequency, r.period, r.omega, 100.0 * r.axial_share,
                  100.0 * r.transverse_share);
    out << line;
  }
}

}  // namespace

void write_modes(hdf5::Group& parent, const frequency::LinearModel& model,
                 const std::vector<frequency::Mode>& modes) {
  auto g = parent.create_group("modes");
  g.set_attribute("count", static_cast<std::int64_t>(modes.size()));
  g.set_attribute("free_nodes", static_cast<std::int64_t>(model.free_count()));
  const auto rows = rows_of(modes);
  g.write_table("table", mode_type(), std::span<const ModeRow>(rows));
  // Shapes: modes x (3 free nodes), x y z of free node 0, then free node 1, ... (mass-normalised).
  const auto n = static_cast<std::size_t>(model.free_count());
  std::vector<double> shapes;
  shapes.reserve(modes.size() * 3 * n);
  for (const auto& m : modes)
    shapes.insert(shapes.end(), m.shape.data(), m.shape.data() + 3 * n);
  g.write_dataset("shapes", shapes, {modes.size(), 3 * n}).set_attribute("units", "m kg^-1/2");
  std::vector<double> positions;
  for (Eigen::Index i = 0; i < model.positions.cols(); ++i)
    for (int k = 0; k < 3; ++k)
      positions.push_back(model.positions(k, i));
  g.write_dataset("node_positions", positions, {static_cast<std::size_t>(model.positions.cols()), 3})
      .set_attribute("units", "m");
  std::vector<std::int64_t> free(model.discretisation.free_nodes.begin(),
                                 model.discretisation.free_nodes.end());
  g.write_dataset("free_node_index", free);
  std::vector<double> tension(model.statics.tension.data(),
                              model.statics.tension.data() + model.statics.tension.size());
  g.write_dataset("static_tension", tension).set_attribute("units", "N");
}

void print_modes(const std::vector<frequency::Mode>& modes, std::ostream& out) {
  print_rows(rows_of(modes), out);
}

bool has_modes(const std::filesystem::path& results) {
  const auto file = hdf5::File::open(results, hdf5::File::Access::read_only);
  return file.contains("modes");
}

void print_modes_table(const std::filesystem::path& results, std::ostream& out) {
  const auto file = hdf5::File::open(results, hdf5::File::Access::read_only);
  const auto g = file.open_group("modes");
  out << results.string() << ": " << g.int_attribute("count") << " natural modes of "
      << g.int_attribute("free_nodes") << " free nodes\n";
  print_rows(g.open_row_table("table", mode_type()).read_all(), out);
}

}  // namespace seacable::io
