// The single-wheel soil bench: drawbar pull, driving torque and sinkage against slip for a wheel under a
// load on each shipped soil, measured through the simulator's joints (mobmanip::sim::run_wheel_bench),
// beside the quasi-static Wong-Reece answer of the library (the sinkage that carries the load, and the
// forces there). The rig and the slips are those of worlds/wheel_bench.world (`rover_sim --world
// wheel_bench` runs its dry sand alone); docs/terramechanics.md plots this CSV
// (scripts/experiments/wheel_bench.py).
//
// usage: wheel_bench [--soil NAME] [--load N] [--radius M] [--width M]   (default: every soil, the world's rig)

#include "mobmanip/sim/wheel_bench.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/world.hpp"
#include "mobmanip/terramechanics.hpp"

namespace {

int usage(int code) {
  std::fprintf(code ? stderr : stdout,
               "usage: wheel_bench [--soil NAME] [--load N] [--radius M] [--width M]\n"
               "  prints slip, drawbar pull, torque and sinkage of the simulated bench and of the model (CSV)\n"
               "  soils: %s\n",
               std::string(mobmanip::kSoilPresetNames).c_str());
  return code;
}

bool number(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end && *end == '\0' && out > 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> soils = {"dry_sand", "sandy_loam", "clayey_soil", "lunar_soil"};
  mobmanip::sim::WheelBenchSpec spec;
  std::vector<double> slips;
  try {
    const mobmanip::sim::WorldDescription world =
        mobmanip::sim::load_world(mobmanip::sim::find_world("wheel_bench.world", "wheel_bench"));
    spec = mobmanip::sim::wheel_bench_spec(world);
    slips = mobmanip::sim::wheel_bench_slips(world.wheel_bench);
  } catch (const mobmanip::sim::InputError& e) {
    std::fprintf(stderr, "wheel_bench: %s\n", e.what());
    return 2;
  }
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(0);
    if (i + 1 >= argc) return usage(2);
    const char* v = argv[++i];
    double x = 0.0;
    if (a == "--soil") {
      soils = {v};
    } else if ((a == "--load" || a == "--radius" || a == "--width") && number(v, x)) {
      (a == "--load" ? spec.load : a == "--radius" ? spec.wheel.radius : spec.wheel.width) = x;
    } else {
      std::fprintf(stderr, "wheel_bench: bad option %s %s\n", a.c_str(), v);
      return 2;
    }
  }
  std::printf("soil,slip,drawbar_pull_n,torque_nm,sinkage_m,model_drawbar_pull_n,model_torque_nm,model_sinkage_m\n");
  try {
    for (const std::string& name : soils) {
      if (!mobmanip::soil_preset(name, spec.soil.params)) {
        std::fprintf(stderr, "wheel_bench: unknown soil '%s'\n", name.c_str());
        return 2;
      }
      spec.soil.type = name;
      for (const auto& p : mobmanip::sim::run_wheel_bench(spec, slips)) {
        const double z = mobmanip::wheel_sinkage_for_load(spec.soil.params, spec.wheel, spec.load, p.slip, 32);
        mobmanip::WheelSoilState st;
        st.sinkage = z;
        st.slip = p.slip;
        const auto m = mobmanip::wheel_soil_forces(spec.soil.params, spec.wheel, st, 32);
        std::printf("%s,%.2f,%.4f,%.5f,%.6f,%.4f,%.5f,%.6f\n", name.c_str(), p.slip, p.drawbar_pull, p.torque,
                    p.sinkage, m.drawbar_pull, m.torque, z);
      }
    }
  } catch (const mobmanip::sim::InputError& e) {
    std::fprintf(stderr, "wheel_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
