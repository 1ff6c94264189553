// The rocker differential: a bar on the body and two rods to the rockers.
//
// The bar is hinged to the body about the body x axis, above and ahead of the rocker pivots; each bar end
// is tied by a massless rod (DBall) to a lever point on its rocker ahead of the pivot. A rocker turning by
// q about its (lateral) pivot moves its lever point vertically by about -d sin q, the rod moves the bar
// end by the same amount, and the bar's rotation moves the other end the opposite way: the rockers turn
// by opposite angles relative to the body.

#include "differential.hpp"

#include "ode_convert.hpp"
#include "rover_builder.hpp"

namespace mobmanip::sim::physics {

dBodyID build_differential(const RoverModel& model, const Rover& rover, const Eigen::Matrix3d& body_rotation,
                           dWorldID world) {
  const int jl = model.rocker_joints[0], jr = model.rocker_joints[1];
  if (jl < 0 || jr < 0 || !rover.joint_ids[static_cast<std::size_t>(jl)] ||
      !rover.joint_ids[static_cast<std::size_t>(jr)])
    return nullptr;
  dVector3 pl, pr;
  dJointGetHingeAnchor(rover.joint_ids[static_cast<std::size_t>(jl)], pl);
  dJointGetHingeAnchor(rover.joint_ids[static_cast<std::size_t>(jr)], pr);
  const Eigen::Vector3d p_left = to_eigen(pl), p_right = to_eigen(pr);
  const Eigen::Vector3d ex = body_rotation.col(0), ez = body_rotation.col(2);
  const double half = 0.5 * (p_left - p_right).norm();
  const double lever = 0.8 * half, rod = 0.6 * half;
  const Eigen::Vector3d a[2] = {p_left + lever * ex, p_right + lever * ex};  // lever points on the rockers
  const Eigen::Vector3d b[2] = {a[0] + rod * ez, a[1] + rod * ez};           // the bar's ends
  const Eigen::Vector3d hinge = 0.5 * (b[0] + b[1]);

  dBodyID bar = dBodyCreate(world);
  dMass m;
  dMassSetBoxTotal(&m, 0.2, 0.02, 2.0 * half, 0.02);
  dMatrix3 R;
  to_ode_rotation(body_rotation, R);
  dMassRotate(&m, R);
  dBodySetMass(bar, &m);
  dBodySetPosition(bar, hinge.x(), hinge.y(), hinge.z());
  dBodySetRotation(bar, R);
  dBodySetAutoDisableFlag(bar, 0);
  dJointID h = dJointCreateHinge(world, nullptr);
  dJointAttach(h, bar, rover.bodies[static_cast<std::size_t>(rover.root_body)].id);
  dJointSetHingeAnchor(h, hinge.x(), hinge.y(), hinge.z());
  dJointSetHingeAxis(h, ex.x(), ex.y(), ex.z());
  const int rocker_joint[2] = {jl, jr};
  for (int s = 0; s < 2; ++s) {
    const int rocker_link = model.joints[static_cast<std::size_t>(rocker_joint[s])].child_link;
    const dBodyID rocker =
        rover.bodies[static_cast<std::size_t>(rover.link_body[static_cast<std::size_t>(rocker_link)])].id;
    dJointID rodj = dJointCreateDBall(world, nullptr);
    dJointAttach(rodj, rocker, bar);
    dJointSetDBallAnchor1(rodj, a[s].x(), a[s].y(), a[s].z());
    dJointSetDBallAnchor2(rodj, b[s].x(), b[s].y(), b[s].z());
    dJointSetDBallDistance(rodj, rod);
    dJointSetDBallParam(rodj, dParamERP, 0.5);  // stiffer than the world default: the loop carries body pitch
  }
  return bar;
}

}  // namespace mobmanip::sim::physics
