// SPDX-License-Identifier: MIT
// `seacable info`: facts about this build, its input format, or a model file (with -o, also as a results
// file). Until the cable solver lands this is the single-case job of scripts/quickstart.
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "seacable/build_info.hpp"
#include "seacable/cable/line_properties.hpp"
#include "seacable/io/diagnostics.hpp"
#include "seacable/io/envelope_results.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/io/modes_results.hpp"
#include "seacable/io/optimize_results.hpp"
#include "seacable/io/results_file.hpp"
#include "seacable/io/text_format.hpp"
#include "study_summary.hpp"

namespace seacable::cli {
namespace {

/// One row of /model/lines; strings point into the model, which outlives the write.
struct LineRow {
  const char* name;
  const char* line_type;
  double length;
  std::int64_t segments;
  double wet_weight_per_length, wet_weight, segment_length, axial_stiffness, segment_stiffness;
  double axial_wave_speed, highest_axial_frequency, highest_mode_damping_ratio, explicit_step_limit;
  double breaking_strain;
};

io::hdf5::CompoundType<LineRow> line_row_type() {
  return io::hdf5::CompoundType<LineRow>{}
      .add("name", &LineRow::name)
      .add("line_type", &LineRow::line_type)
      .add("length", &LineRow::length, "m")
      .add("segments", &LineRow::segments)
      .add("wet_weight_per_length", &LineRow::wet_weight_per_length, "N/m")
      .add("wet_weight", &LineRow::wet_weight, "N")
      .add("segment_length", &LineRow::segment_length, "m")
      .add("axial_stiffness", &LineRow::axial_stiffness, "N")
      .add("segment_stiffness", &LineRow::segment_stiffness, "N/m")
      .add("axial_wave_speed", &LineRow::axial_wave_speed, "m/s")
      .add("highest_axial_frequency", &LineRow::highest_axial_frequency, "rad/s")
      .add("highest_mode_damping_ratio", &LineRow::highest_mode_damping_ratio, "1")
      .add("explicit_step_limit", &LineRow::explicit_step_limit, "s")
      .add("breaking_strain", &LineRow::breaking_strain, "-");
}

std::vector<LineRow> describe_lines(const model::Model& m) {
  std::vector<LineRow> rows;
  for (const auto& line : m.lines) {
    const auto p = cable::line_properties(m, line);
    rows.push_back({line.name.c_str(), line.line_type.c_str(), line.length, line.segments,
                    p.wet_weight_per_length, p.wet_weight, p.segment_length, p.axial_stiffness,
                    p.segment_stiffness, p.axial_wave_speed, p.highest_axial_frequency,
                    p.highest_mode_damping_ratio, p.explicit_step_limit, p.breaking_strain});
    std::cout << "  line " << line.name << ": " << io::format_number(line.length, "%.6g") << " m of "
              << line.line_type << " in " << line.segments << " segments of "
              << io::format_number(p.segment_length, "%.3g") << " m; wet weight "
              << io::format_number(p.wet_weight_per_length, "%.4g") << " N/m ("
              << io::format_number(p.wet_weight / 1e3, "%.4g") << " kN); axial wave speed "
              << io::format_number(p.axial_wave_speed, "%.4g") << " m/s; explicit step limit "
              << io::format_number(p.explicit_step_limit * 1e3, "%.3g") << " ms (damping ratio "
              << io::format_number(p.highest_mode_damping_ratio, "%.3g")
              << " at the top axial mode); breaks at strain " << io::format_number(p.breaking_strain, "%.3g")
              << "\n";
  }
  return rows;
}

int describe_model(const std::string& file, const std::optional<std::string>& output,
                   const Invocation& invocation) {
  const auto start = io::utc_now_iso8601();
  io::ModelInput input;
  try {
    input = io::load_model(file);
  } catch (const io::InputError& e) {
    std::cerr << e.diagnostics().text();
    return exit_input_error;  // nothing has been written
  }
  const model::Model& m = input.model;
  std::cout << file << ": " << (m.title.empty() ? "(untitled)" : "\"" + m.title + "\"") << ", "
            << m.lines.size() << " line(s), " << m.points.size() << " point(s), " << m.buoys.size()
            << " buoy(s), water depth " << io::format_number(m.environment.water_depth, "%.6g") << " m\n";
  const auto rows = describe_lines(m);
  const double dt = cable::explicit_step_limit(m);
  std::cout << "  explicit time step limit of the model: " << io::format_number(dt * 1e3, "%.3g") << " ms\n";
  if (!output) return exit_ok;

  io::Provenance provenance{
      input.path, input.text,           io::join_command_line(invocation.argc, invocation.argv), "", start,
      1,          omp_get_max_threads()};
  io::ResultsFile results(*output, provenance);
  auto group = results.root().create_group("model");
  group.set_attribute("title", m.title);
  group.set_attribute("explicit_step_limit", dt);
  group.write_table("lines", line_row_type(), std::span<const LineRow>(rows));
  results.commit();
  std::cout << "results: " << std::filesystem::absolute(*output).string() << "\n";
  return exit_ok;
}

}  // namespace

Action add_info(CLI::App& app, const Invocation& invocation) {
  auto* command = app.add_subcommand("info", "Facts about this build, its input format, or a model file");
  struct Options {
    bool keys = false;
    std::string file;
    std::optional<std::string> output;
    bool csv = false;
  };
  auto options = std::make_shared<Options>();
  command->add_flag("--input-keys", options->keys, "Print the reference of every input key (Markdown)");
  command->add_option("file", options->file,
                      "A model file to describe (lines, discretisation, stable step), or a study's results "
                      "file (.h5) to summarise");
  command->add_flag(
      "--csv", options->csv,
      "With a study's results file: print its case table as CSV (an envelope's: its limits table)");
  command->add_option("-o,--output", options->output,
                      "Also write the description to this results file (.h5)");
  return [options, invocation] {
    if (options->keys) {
      std::cout << io::input_reference_markdown();
      return int{exit_ok};
    }
    if (!options->file.empty() && is_study_results(options->file)) {
      try {
        if (io::has_optimization(options->file))
          io::print_optimization_table(options->file, std::cout);
        else if (io::has_modes(options->file))
          io::print_modes_table(options->file, std::cout);
        else if (io::has_envelope(options->file))
          options->csv ? io::write_envelope_csv(options->file, std::cout)
                       : io::print_envelope_table(options->file, std::cout);
        else if (options->csv)
          write_case_csv(options->file, std::cout);
        else
          print_study_summary(options->file, std::cout);
      } catch (const std::exception& e) {
        std::cerr << "seacable info: " << options->file << ": " << e.what()
                  << " (not a study's results file, or a study still writing it)\n";
        return int{exit_failure};
      }
      return int{exit_ok};
    }
    if (options->csv) {
      std::cerr << "seacable info: --csv needs a study's results file (.h5), not " << options->file << "\n";
      return int{exit_input_error};
    }
    if (!options->file.empty()) return describe_model(options->file, options->output, invocation);
    std::cout << "seacable " << version() << " (" << git_describe() << ")\n";
    return int{exit_ok};
  };
}

}  // namespace seacable::cli
