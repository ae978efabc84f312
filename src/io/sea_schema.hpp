// SPDX-License-Identifier: MIT
// The input schema of the sea ([sea] and its tables) and of the vessel ([vessel]); private to io.
#pragma once

#include "schema.hpp"
#include "seacable/model/sea.hpp"

namespace seacable::io::detail {

/// [sea]: stretching, infinite_depth and the tables [sea.spectrum], [sea.regular_wave], [sea.realisation].
/// Built once, on first use; the nested schemas live as long as the program.
const TableSchema<model::Sea>& sea_schema();

/// [vessel]: the RAO (or motion) file, placement, the point it drives and the file's conventions.
const TableSchema<model::Vessel>& vessel_schema();

}  // namespace seacable::io::detail
