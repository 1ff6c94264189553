#pragma once
/// \file
/// \brief A single-wheel test bench on soft soil (docs/terramechanics.md): a wheel on a carriage that
/// travels at a set speed while the wheel turns at the rate that gives a set slip, under a set vertical
/// load, as in a soil-bin experiment. It measures, through the ODE joints, the drawbar pull (the force
/// the carriage's drive must hold back), the driving torque (the wheel motor's) and the sinkage, for each
/// slip in turn. The soil forces come from the same stage as the rover's wheels (the world's <soil>).

#include <string>
#include <vector>

#include "mobmanip/sim/world.hpp"
#include "mobmanip/terramechanics.hpp"

namespace mobmanip::sim {

/// The bench's set-up.
struct WheelBenchSpec {
  WheelShape wheel{0.1, 0.08};  ///< m
  double wheel_mass = 1.0;      ///< kg (the load includes it)
  double load = 50.0;           ///< N, the vertical load on the wheel (wheel and sled weigh load / g)
  double speed = 0.05;          ///< m/s, the carriage's forward speed
  double gravity = 9.81;        ///< m/s^2
  double dt = 0.001;            ///< s
  double settle = 1.5;          ///< s at each slip before measuring
  double measure = 1.0;         ///< s of averaging at each slip
  SoilSpec soil;                ///< its region is set by the bench (a strip along +x from the start)
};

/// What the bench measured at one slip (averages over the measuring window).
struct WheelBenchPoint {
  double slip = 0.0;          ///< the set slip, 1 - v / (r omega)
  double drawbar_pull = 0.0;  ///< N, the carriage drive's holding force (forward pull of the wheel)
  double torque = 0.0;        ///< N m, the wheel motor's torque
  double sinkage = 0.0;       ///< m
  double normal = 0.0;        ///< N, the soil's normal force (equals the load when settled)
};

/// \brief Runs the bench at each of `slips` (each in [0, 0.95]), in order, on one soil strip; deterministic.
/// \throws InputError for a slip out of range, a non-positive load, speed or wheel size, or a soil that
/// soil_error() refuses (the message names the value).
std::vector<WheelBenchPoint> run_wheel_bench(const WheelBenchSpec& spec, const std::vector<double>& slips);

}  // namespace mobmanip::sim
