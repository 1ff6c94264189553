// Soft soil: rut grids and the wheel-soil forces (soil.hpp).

#include "soil.hpp"

#include <algorithm>
#include <cmath>

#include "ode_convert.hpp"
#include "rover_builder.hpp"
#include "terrain_builder.hpp"

namespace mobmanip::sim::physics {
namespace {

// the terrain's upward unit normal at (x, y), from central differences over `step`
Eigen::Vector3d terrain_normal(const Terrain& terrain, double x, double y, double step) {
  const double dx = (terrain.height(x + step, y) - terrain.height(x - step, y)) / (2.0 * step);
  const double dy = (terrain.height(x, y + step) - terrain.height(x, y - step)) / (2.0 * step);
  return Eigen::Vector3d(-dx, -dy, 1.0).normalized();
}

// the wheel's collision cylinder in its link: radius, width and centre (the first cylinder; else the
// model's wheel radius and a width of half of it, centred on the link)
void wheel_cylinder(const RoverModel& model, int link, double radius, WheelShape& shape, Frame& centre) {
  shape = WheelShape{radius, 0.5 * radius};
  centre = Frame{};
  for (const Geometry& g : model.links[static_cast<std::size_t>(link)].collisions) {
    if (g.type != GeometryType::Cylinder) continue;
    shape = WheelShape{g.radius, g.length};
    centre = g.origin;
    return;
  }
}

}  // namespace

// ---- SoilPatch -------------------------------------------------------------------------------------------
SoilPatch::SoilPatch(const SoilSpec& spec) : spec_(spec) {
  nx_ = static_cast<int>(std::floor((spec.region[2] - spec.region[0]) / spec.cell)) + 2;
  ny_ = static_cast<int>(std::floor((spec.region[3] - spec.region[1]) / spec.cell)) + 2;
  depth_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0.0f);
}

double SoilPatch::rut(double x, double y) const {
  if (!contains(x, y)) return 0.0;
  const double u = (x - spec_.region[0]) / spec_.cell, v = (y - spec_.region[1]) / spec_.cell;
  const int i = std::min(static_cast<int>(u), nx_ - 2), j = std::min(static_cast<int>(v), ny_ - 2);
  const double fu = u - i, fv = v - j;
  auto at = [&](int a, int b) {
    return static_cast<double>(
        depth_[static_cast<std::size_t>(b) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(a)]);
  };
  return (1.0 - fv) * ((1.0 - fu) * at(i, j) + fu * at(i + 1, j)) +
         fv * ((1.0 - fu) * at(i, j + 1) + fu * at(i + 1, j + 1));
}

void SoilPatch::press(const Eigen::Vector3d& centre, const Eigen::Vector3d& travel, const Eigen::Vector3d& lateral,
                      const WheelShape& wheel, double contact_length, const Terrain& terrain) {
  const double reach = std::max(contact_length, 0.5 * wheel.width) + spec_.cell;
  const double x0 = (centre.x() - reach - spec_.region[0]) / spec_.cell,
               x1 = (centre.x() + reach - spec_.region[0]) / spec_.cell;
  const double y0 = (centre.y() - reach - spec_.region[1]) / spec_.cell,
               y1 = (centre.y() + reach - spec_.region[1]) / spec_.cell;
  const int i0 = std::max(0, static_cast<int>(std::ceil(x0))), i1 = std::min(nx_ - 1, static_cast<int>(std::floor(x1)));
  const int j0 = std::max(0, static_cast<int>(std::ceil(y0))), j1 = std::min(ny_ - 1, static_cast<int>(std::floor(y1)));
  const double r2 = wheel.radius * wheel.radius, keep = 1.0 - spec_.rebound;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const Eigen::Vector3d node(spec_.region[0] + i * spec_.cell, spec_.region[1] + j * spec_.cell, centre.z());
      const Eigen::Vector3d d = node - centre;
      const double along = d.dot(travel);
      if (along > 0.0 || along < -contact_length || std::fabs(d.dot(lateral)) > 0.5 * wheel.width) continue;
      const double rim = centre.z() - std::sqrt(std::max(0.0, r2 - along * along));
      const double depth = (terrain.height(node.x(), node.y()) - rim) * keep;
      float& stored = depth_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i)];
      if (depth > stored) stored = static_cast<float>(depth);
    }
  }
}

// ---- SoilStage -------------------------------------------------------------------------------------------
SoilStage::SoilStage(const WorldDescription& world, const RoverModel& model, const Rover& rover) {
  patches_.reserve(world.soils.size());
  for (const SoilSpec& s : world.soils) patches_.emplace_back(s);
  patch_of_.fill(-1);
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    Wheel& w = wheel_[i];
    w.joint = rover.wheel_joint[i];
    w.link = model.joints[static_cast<std::size_t>(model.wheel_joints[i])].child_link;
    w.body = rover.bodies[static_cast<std::size_t>(rover.link_body[static_cast<std::size_t>(w.link)])].id;
    wheel_cylinder(model, w.link, model.geometry.wheel_radius[i], w.shape, w.centre_in_link);
  }
}

int SoilStage::patch_at(double x, double y) const {
  for (std::size_t p = 0; p < patches_.size(); ++p)
    if (patches_[p].contains(x, y)) return static_cast<int>(p);
  return -1;
}

double SoilStage::surface(const Terrain& terrain, double x, double y) const {
  const int p = patch_at(x, y);
  return terrain.height(x, y) - (p >= 0 ? patches_[static_cast<std::size_t>(p)].rut(x, y) : 0.0);
}

void SoilStage::locate(const Rover& rover) {
  if (patches_.empty()) return;
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    centre_[i] = (rover.link_pose(wheel_[i].link) * wheel_[i].centre_in_link).translation;
    patch_of_[i] = patch_at(centre_[i].x(), centre_[i].y());
    on_soil_[i] = patch_of_[i] >= 0;
  }
}

void SoilStage::apply(const Terrain& terrain, WheelContacts& contacts) {
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    wheels_[i] = WheelSoil{};
    wheels_[i].on_soil = on_soil_[i];
    if (on_soil_[i]) apply_wheel(i, terrain, contacts);
  }
}

void SoilStage::apply_wheel(std::size_t i, const Terrain& terrain, WheelContacts& contacts) {
  Wheel& w = wheel_[i];
  const Eigen::Vector3d& c = centre_[i];  // the bodies have not moved since locate()
  dVector3 axis;
  dJointGetHingeAxis(w.joint, axis);
  Eigen::Vector3d point;
  wheels_[i] = soil_wheel_step(patches_[static_cast<std::size_t>(patch_of_[i])], terrain, w.body, c, to_eigen(axis),
                               w.shape, w.travel_sign, point);
  if (!(wheels_[i].sinkage > 0.0)) return;
  contacts.touch[i] = true;
  contacts.point[i] = point;
}

// The wheel frame on the ground: n the surface normal, f the rolling direction (n x f = the axis about
// which a positive rotation rolls the wheel along f), l = n x f.
WheelSoil soil_wheel_step(SoilPatch& patch, const Terrain& terrain, dBodyID body, const Eigen::Vector3d& c,
                          const Eigen::Vector3d& axle, const WheelShape& shape, double& travel_sign,
                          Eigen::Vector3d& contact) {
  WheelSoil out;
  out.on_soil = true;
  const SoilSpec& spec = patch.spec();
  const Eigen::Vector3d n = terrain_normal(terrain, c.x(), c.y(), spec.cell);
  Eigen::Vector3d f = axle.cross(n);
  if (!(f.norm() > 1e-6)) return out;  // on its side: no rolling direction
  f.normalize();
  dVector3 pv;
  dBodyGetPointVel(body, c.x(), c.y(), c.z(), pv);
  const Eigen::Vector3d v = to_eigen(pv), omega = to_eigen(dBodyGetAngularVel(body));
  double rim = shape.radius * omega.cross(n).dot(f);
  if (rim < 0.0) {  // look along the rim's motion (wheel_slip's convention)
    f = -f;
    rim = -rim;
  }
  const Eigen::Vector3d l = n.cross(f);
  const double vx = v.dot(f), vy = v.dot(l);
  // the wheel travels (and presses its rut) only above half the regularising speed: a standing wheel's
  // jitter must not flip the side it samples the surface on (ahead: virgin soil; behind: its own rut)
  const bool travelling = std::fabs(vx) > 0.5 * spec.v_min;
  if (travelling) travel_sign = vx > 0.0 ? 1.0 : -1.0;
  const Eigen::Vector3d travel = travel_sign * f;
  // the surface ahead of the wheel, beyond the grid nodes its own rut reaches
  const double lead = 1.5 * spec.cell;
  const double qx = c.x() + lead * travel.x(), qy = c.y() + lead * travel.y();
  const double rut = patch.rut(qx, qy);
  const Eigen::Vector3d q(qx, qy, terrain.height(qx, qy) - rut);
  out.rut = rut;
  const double sinkage = std::min(shape.radius - n.dot(c - q), 0.95 * shape.radius);
  if (!(sinkage > 0.0)) return out;
  WheelSoilState state;
  state.sinkage = sinkage;
  state.slip = wheel_slip(rim, vx, spec.v_min);
  state.slip_angle = std::atan2(vy, std::max(std::fabs(vx), spec.v_min));
  state.pre_sinkage = rut;
  const WheelSoilForces soil = wheel_soil_forces(spec.params, shape, state, spec.points);
  const double normal = std::max(0.0, soil.normal - spec.damping * v.dot(n));
  const Eigen::Vector3d force = normal * n + soil.drawbar_pull * f + soil.lateral * l;
  dBodyAddForceAtPos(body, force.x(), force.y(), force.z(), c.x(), c.y(), c.z());
  const Eigen::Vector3d torque = -soil.torque * l;
  dBodyAddTorque(body, torque.x(), torque.y(), torque.z());
  out.sinkage = sinkage;
  out.slip = state.slip;
  out.slip_angle = state.slip_angle;
  out.normal = normal;
  out.force = force;
  out.drawbar_pull = soil.drawbar_pull;
  out.torque = soil.torque;
  contact = c - (shape.radius - sinkage) * n;
  if (spec.deform && travelling) patch.press(c, travel, l, shape, shape.radius * std::sin(soil.entry_angle), terrain);
  return out;
}

}  // namespace mobmanip::sim::physics
