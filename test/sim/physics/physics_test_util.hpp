#pragma once
// Helpers shared by the step pipeline's unit tests: a bare ODE world to build one stage into.

#include <ode/ode.h>

#include "physics/ode_handles.hpp"

namespace mobmanip::sim::physics::test {

/// ODE initialised (once per process) and an empty world with gravity `gz` (m/s^2) along z.
inline WorldHandle make_ode_world(double gz = 0.0) {
  static const bool initialised = [] {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    return true;
  }();
  (void)initialised;
  WorldHandle w(dWorldCreate());
  dWorldSetGravity(w.get(), 0.0, 0.0, gz);
  return w;
}

}  // namespace mobmanip::sim::physics::test
