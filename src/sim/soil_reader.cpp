// The readers of the soft-soil elements (soil_reader.hpp): <soil> and the single-wheel bench's <wheel_bench>.

#include "soil_reader.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <string>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/world.hpp"
#include "mobmanip/terramechanics.hpp"
#include "text.hpp"
#include "world_element.hpp"

namespace mobmanip::sim::detail {

// <soil>: a preset (or "custom") with any of its parameters overridden (the schema's rows, over the preset's
// values), a region and the rut grid
void read_soil(const tinyxml2::XMLElement* c, const std::string& file, WorldDescription& w) {
  const Element e(c, file, attributes("soil", {"type", "region", "deform"}));
  e.require("type");
  SoilSpec soil;
  soil.line = e.line();
  soil.type = e.text("type");
  if (soil.type == "custom") {
    for (const char* key : {"n", "k_c", "k_phi", "cohesion", "friction_deg", "shear_modulus"})
      if (!e.has(key)) e.fail("<soil type=\"custom\"> needs attribute '" + std::string(key) + "'");
    soil.params.lateral_shear_modulus = -1.0;  // then K_y = K unless given
  } else if (!soil_preset(soil.type, soil.params)) {
    e.fail("attribute 'type' of <soil>: unknown soil '" + soil.type + "' (known: " + std::string(kSoilPresetNames) +
           ", custom)");
  }
  if (e.has("region")) {
    const auto g = e.numbers("region", 4, kMaxCoordinate);
    if (!(g[2] > g[0] && g[3] > g[1]))
      e.fail("attribute 'region' of <soil>: expected x_min y_min x_max y_max with max > min");
    soil.region = Eigen::Vector4d(g[0], g[1], g[2], g[3]);
  }
  e.boolean("deform", soil.deform);
  w.soils.push_back(soil);
  read_schema_attributes(e, "soil", w, w.soils.size() - 1);
  SoilSpec& read = w.soils.back();
  SoilParameters& p = read.params;
  if (p.lateral_shear_modulus < 0.0) p.lateral_shear_modulus = p.shear_modulus;
  const std::string why = soil_error(p);
  if (!why.empty()) e.fail("<soil>: " + why);
  const double nodes = (std::floor((read.region[2] - read.region[0]) / read.cell) + 2.0) *
                       (std::floor((read.region[3] - read.region[1]) / read.cell) + 2.0);
  if (nodes > kMaxSoilNodes)
    e.fail("<soil>: the region holds " + format_number(nodes) + " rut-grid nodes of " + format_number(read.cell) +
           " m, more than " + format_number(kMaxSoilNodes) + " (a larger cell or a smaller region)");
}

// <wheel_bench>: every attribute is a number of the schema (the cross checks are wheel_bench_spec()'s, once
// the whole world is read)
void read_wheel_bench(const tinyxml2::XMLElement* c, const std::string& file, WorldDescription& w) {
  const Element e(c, file, attributes("wheel_bench", {}));
  w.wheel_bench.enabled = true;
  w.wheel_bench.line = e.line();
  read_schema_attributes(e, "wheel_bench", w);
}

}  // namespace mobmanip::sim::detail
