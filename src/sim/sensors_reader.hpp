#pragma once
// Internal: the one reader of a <sensors> element (sensors_reader.cpp), for a world file (world_loader.cpp)
// and for a rover URDF's <mobmanip_rover> (rover_roles.cpp) alike: the same elements, attributes, ranges and
// messages.

#include <string>

#include "mobmanip/sim/sensors.hpp"
#include "mobmanip/sim/world.hpp"

namespace tinyxml2 {
class XMLElement;
}

namespace mobmanip::sim::detail {

/// \brief The sensors `sensors` (a <sensors> element of `file`) declares (docs/world-format.md, Sensors),
/// each spec's `line` its element's. Checks each attribute and its range, not the cross checks of
/// check_sensors() (nor the rates against a physics dt).
/// \throws InputError "FILE:LINE: message" (one line) at the offending element of `file`.
SensorsSpec read_sensors_element(const tinyxml2::XMLElement* sensors, const std::string& file);

/// The same into `world.sensors` (the schema's rows, which read the single sensors' numbers, address a world).
void read_sensors_into(const tinyxml2::XMLElement* sensors, const std::string& file, WorldDescription& world);

}  // namespace mobmanip::sim::detail
