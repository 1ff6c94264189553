#pragma once
// Internal: the rows of the parameter schema (world_parameters.cpp), which the world file reader
// (world_loader.cpp) reads its numeric attributes from and `--set` applies.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "mobmanip/sim/world.hpp"

namespace mobmanip::sim::detail {

/// \brief One row of the parameter schema: a world-file attribute, a `--set` key, or both.
///
/// A row with an element holds its value in `count(w)` elements of the world (1 for a one-off element
/// such as <physics>, every <stairs> for a repeated one); `get` and `set` read and write element i's value
/// in the units the file and `--set` write (deg for angles: the stored value is value * scale).
struct SchemaRow {
  ParameterInfo info;  ///< key ("" for an attribute only), type, unit, range, default, element, attribute, help
  double scale = 1.0;  ///< stored value = value * scale (kDegToRad for an angle)
  std::function<std::size_t(const WorldDescription&)> count;
  std::function<double(const WorldDescription&, std::size_t)> get;
  std::function<void(WorldDescription&, std::size_t, double)> set;
  /// element i's own upper limit where it is below info.max, and what to call it in a --set message
  /// ("the dynamic rock field of line 5"); empty: info.max for every element
  std::function<double(const WorldDescription&, std::size_t, std::string* what)> element_max;
  /// a `--set` key that is not one attribute (friction, rover.x, arm.q, ...): applies the parsed values
  std::function<void(WorldDescription&, const std::vector<double>&)> apply;
};

/// Every row, in a fixed order: `--set help` lists the keyed ones in it, the reader reads in it.
const std::vector<SchemaRow>& schema_rows();

}  // namespace mobmanip::sim::detail
