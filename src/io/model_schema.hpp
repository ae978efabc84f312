// SPDX-License-Identifier: MIT
// The schema of a model file (private to io).
#pragma once

#include "schema.hpp"
#include "seacable/model/model.hpp"

namespace seacable::io::detail {

/// Every key of a model file; built once, on first use.
const TableSchema<model::Model>& model_schema();

}  // namespace seacable::io::detail
