#pragma once
// Internal: the readers of the soft-soil elements of a world file (soil_reader.cpp), called by the world
// file reader (world_loader.cpp): <soil> (docs/terramechanics.md) and the single-wheel bench's <wheel_bench>.

#include <string>

#include "mobmanip/sim/world.hpp"

namespace tinyxml2 {
class XMLElement;
}

namespace mobmanip::sim::detail {

/// \brief Appends the <soil> element `soil` of `file` to `world.soils`: its preset, the parameters it
/// overrides, its region and rut grid, each checked. \throws InputError "FILE:LINE: message".
void read_soil(const tinyxml2::XMLElement* soil, const std::string& file, WorldDescription& world);

/// \brief Reads the <wheel_bench> element `bench` of `file` into `world.wheel_bench` (enabled, its line, the
/// schema's numbers). \throws InputError "FILE:LINE: message".
void read_wheel_bench(const tinyxml2::XMLElement* bench, const std::string& file, WorldDescription& world);

}  // namespace mobmanip::sim::detail
