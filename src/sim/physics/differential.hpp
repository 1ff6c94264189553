#pragma once
// The rocker differential linkage in ODE (internal).

#include <ode/ode.h>

#include <Eigen/Core>

#include "mobmanip/sim/rover_model.hpp"

namespace mobmanip::sim::physics {

struct Rover;

/// \brief Builds the differential: a bar hinged to the body about the body x axis, above and ahead of the
/// rocker pivots, each end tied by a massless rod (dJointDBall) to a lever point on its rocker ahead of
/// the pivot, so that the rockers turn by opposite angles relative to the body (body pitch = mean of the
/// rockers' pitch). `body_rotation` is the body's world rotation now. Returns the bar, or null (no ODE
/// object made) when either rocker joint is missing or merged into the body (suspension locked).
dBodyID build_differential(const RoverModel& model, const Rover& rover, const Eigen::Matrix3d& body_rotation,
                           dWorldID world);

}  // namespace mobmanip::sim::physics
