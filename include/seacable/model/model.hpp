// SPDX-License-Identifier: MIT
// The whole physical system of one run: environment, line types, points, lines, buoys, settings.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seacable/model/body.hpp"
#include "seacable/model/compensator.hpp"
#include "seacable/model/environment.hpp"
#include "seacable/model/line.hpp"
#include "seacable/model/line_type.hpp"
#include "seacable/model/point.hpp"
#include "seacable/model/sea.hpp"
#include "seacable/model/simulation_settings.hpp"

namespace seacable::model {

/// A plain value: build it in code or load it with io::load_model; check it with model::check.
struct Model {
  std::string title{};
  Environment environment{};
  std::vector<LineType> line_types{};
  std::vector<Point> points{};
  std::vector<Line> lines{};
  std::vector<Buoy> buoys{};
  std::vector<Body> bodies{};  ///< rigid bodies; lines attach to their connections as "body.connection"
  SimulationSettings simulation{};
  std::optional<Sea> sea{};                  ///< [sea]: waves; none = still water (the current still applies)
  std::optional<Vessel> vessel{};            ///< [vessel]: what moves a prescribed point
  std::optional<Compensator> compensator{};  ///< [compensator]: passive heave compensator at a line's end B

  [[nodiscard]] const LineType* find_line_type(const std::string& name) const;
  [[nodiscard]] const Point* find_point(const std::string& name) const;
  [[nodiscard]] const Line* find_line(const std::string& name) const;
  [[nodiscard]] const Body* find_body(const std::string& name) const;
  /// A line end written "body.connection": the body and the connection, or nulls when it names none.
  [[nodiscard]] std::pair<const Body*, const Connection*> find_connection(const std::string& end) const;
  /// Initial global position of a line end: a point, or a body connection at the body's initial pose.
  [[nodiscard]] std::optional<Eigen::Vector3d> end_position(const std::string& end) const;
};

}  // namespace seacable::model
