// A controller of your own in the simulator: drive a figure eight on flat ground.
//
// Derive from mobmanip::sim::Controller, fill the RoverCommand in update(), and hand the controller to
// run_simulation() through RunOptions::controller. The controller sees the rover's state at the control
// rate and may use anything in libmobmanip; here the Ackermann steering of icr.hpp turns a curvature
// and a speed into steering angles and wheel rates.
//
// usage: custom_controller [WORLD_FILE]   (default: worlds/flat.world of the source tree)

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "mobmanip/icr.hpp"
#include "mobmanip/rocker_bogie.hpp"
#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/package_path.hpp"
#include "mobmanip/sim/run.hpp"

namespace {

/// Two circles of radius `radius`, left then right, each closed when the heading has turned a full turn.
class FigureEight : public mobmanip::sim::Controller {
 public:
  FigureEight(double radius, double speed) : radius_(radius), speed_(speed) {}

  void start(const mobmanip::sim::RoverModel& model, const mobmanip::sim::WorldDescription&) override {
    wheels_ = mobmanip::RockerBogieModel(model.geometry);
  }

  void update(const mobmanip::sim::RoverState& s, mobmanip::sim::RoverCommand& command) override {
    // heading turned since the last call, accumulated without wrapping
    if (started_) turned_ += std::remainder(s.yaw - last_yaw_, 2.0 * mobmanip::kPi);
    started_ = true;
    last_yaw_ = s.yaw;
    if (std::fabs(turned_) >= 2.0 * mobmanip::kPi) {  // a circle closed: the other way round
      turned_ = 0.0;
      left_ = !left_;
      ++laps_;
    }
    const double curvature = (left_ ? 1.0 : -1.0) / radius_;
    const mobmanip::WheelCommand w = mobmanip::icr_steering(wheels_, curvature, laps_ < 2 ? speed_ : 0.0);
    for (int i = 0; i < mobmanip::kWheelCount; ++i) {
      command.steer[static_cast<std::size_t>(i)] = w.steering[static_cast<std::size_t>(i)];
      // hold the wheels until the steering has turned to its angles
      const bool aligned =
          std::fabs(s.steer[static_cast<std::size_t>(i)] - w.steering[static_cast<std::size_t>(i)]) < 0.05;
      command.wheel_rate[static_cast<std::size_t>(i)] = aligned ? w.rate[static_cast<std::size_t>(i)] : 0.0;
    }
  }

  bool finished() const override { return laps_ >= 2; }
  bool driving() const override { return !finished(); }
  int laps() const { return laps_; }

 private:
  double radius_, speed_;
  mobmanip::RockerBogieModel wheels_{mobmanip::RockerBogieGeometry{}};
  bool started_ = false, left_ = true;
  double last_yaw_ = 0.0, turned_ = 0.0;
  int laps_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")))) {
    const bool help = argc == 2;
    std::fprintf(help ? stdout : stderr,
                 "usage: custom_controller [WORLD]\n"
                 "Drives a figure eight (two circles of 1.2 m radius) with a user controller in the simulator;\n"
                 "exits 0 when the rover is back at its start. WORLD defaults to the project's flat.world\n"
                 "(package://mobmanip/worlds/flat.world, from the source tree or the installed data).\n");
    return help ? 0 : 2;
  }
  mobmanip::sim::RunOptions options;
  options.world_path = argc > 1 ? argv[1] : mobmanip::sim::resolve_package_uri("package://mobmanip/worlds/flat.world");
  if (options.world_path.empty()) {
    std::fprintf(stderr, "custom_controller: no data folder holds worlds/flat.world; give a WORLD (see --help)\n");
    return 2;
  }
  options.duration = 60.0;
  FigureEight eight(1.2, 0.3);
  options.controller = &eight;
  try {
    const mobmanip::sim::RunSummary s = mobmanip::sim::run_simulation(options);
    std::printf("figure eight: %s after %.1f s, %d circles, %.2f m driven, ended %.3f m from the start\n",
                mobmanip::sim::outcome_name(s.outcome), s.sim_time_s, eight.laps(), s.distance_m,
                std::hypot(s.final_x, s.final_y));
    // two circles of radius R: 4 pi R driven, back where it started
    const bool ok = s.outcome == mobmanip::sim::Outcome::Completed &&
                    std::fabs(s.distance_m - 4.0 * mobmanip::kPi * 1.2) < 0.5 && std::hypot(s.final_x, s.final_y) < 0.3;
    return ok ? 0 : 1;
  } catch (const mobmanip::sim::InputError& e) {
    std::fprintf(stderr, "custom_controller: %s\n", e.what());
    return 2;
  }
}
