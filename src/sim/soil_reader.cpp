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

// <soil>: a preset (or "custom") with any of its parameters overridden, a region and the rut grid
void read_soil(const tinyxml2::XMLElement* c, const std::string& file, WorldDescription& w) {
  Element e(c, file,
            {"type", "region", "cell", "damping", "rebound", "deform", "points", "v_min", "n", "k_c", "k_phi",
             "cohesion", "friction_deg", "shear_modulus", "lateral_shear_modulus", "a0", "a1", "exit_ratio"});
  e.require("type");
  SoilSpec soil;
  soil.line = e.line();
  soil.type = e.text("type");
  if (soil.type == "custom") {
    for (const char* key : {"n", "k_c", "k_phi", "cohesion", "friction_deg", "shear_modulus"})
      if (!e.has(key)) e.fail("<soil type=\"custom\"> needs attribute '" + std::string(key) + "'");
  } else if (!soil_preset(soil.type, soil.params)) {
    e.fail("attribute 'type' of <soil>: unknown soil '" + soil.type + "' (known: " + std::string(kSoilPresetNames) +
           ", custom)");
  }
  SoilParameters& p = soil.params;
  if (soil.type == "custom") p.lateral_shear_modulus = -1.0;  // then K_y = K unless given
  e.number("n", p.n, 1e-3, 3.0);
  e.number("k_c", p.k_c, 0.0, 1e9);
  e.number("k_phi", p.k_phi, 1e-3, 1e10);
  e.number("cohesion", p.cohesion, 0.0, 1e7);
  e.angle("friction_deg", p.friction_angle, 0.0, 80.0);
  e.number("shear_modulus", p.shear_modulus, 1e-5, 1.0);
  if (p.lateral_shear_modulus < 0.0) p.lateral_shear_modulus = p.shear_modulus;
  e.number("lateral_shear_modulus", p.lateral_shear_modulus, 1e-5, 1.0);
  e.number("a0", p.max_stress_a0, 0.0, 0.99);
  e.number("a1", p.max_stress_a1, -0.99, 0.99);
  e.number("exit_ratio", p.exit_angle_ratio, 0.0, 0.99);
  const std::string why = soil_error(p);
  if (!why.empty()) e.fail("<soil>: " + why);
  if (e.has("region")) {
    const auto g = e.numbers("region", 4, kMaxCoordinate);
    if (!(g[2] > g[0] && g[3] > g[1]))
      e.fail("attribute 'region' of <soil>: expected x_min y_min x_max y_max with max > min");
    soil.region = Eigen::Vector4d(g[0], g[1], g[2], g[3]);
  }
  e.number("cell", soil.cell, 1e-3, 1.0);
  const double nodes = (std::floor((soil.region[2] - soil.region[0]) / soil.cell) + 2.0) *
                       (std::floor((soil.region[3] - soil.region[1]) / soil.cell) + 2.0);
  if (nodes > kMaxSoilNodes)
    e.fail("<soil>: the region holds " + format_number(nodes) + " rut-grid nodes of " + format_number(soil.cell) +
           " m, more than " + format_number(kMaxSoilNodes) + " (a larger cell or a smaller region)");
  e.number("damping", soil.damping, 0.0, 1e7);
  e.number("rebound", soil.rebound, 0.0, 1.0);
  e.boolean("deform", soil.deform);
  double points = soil.points;
  e.scalar("points", points, 2.0, 32.0, true);
  soil.points = static_cast<int>(points);
  e.number("v_min", soil.v_min, 1e-4, 1.0);
  w.soils.push_back(soil);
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
