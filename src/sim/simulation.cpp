// The ODE world: the step pipeline's stages (physics/) wired together. Construction builds the terrain,
// the rover with its differential, the contact stage, the actuators and the readout; a step applies the
// actuators, makes the contacts, runs the solver and reads the state back.

#include "mobmanip/sim/simulation.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "mobmanip/sim/error.hpp"
#include "physics/actuators.hpp"
#include "physics/contacts.hpp"
#include "physics/loads.hpp"
#include "physics/ode_convert.hpp"
#include "physics/ode_handles.hpp"
#include "physics/ray_cast.hpp"
#include "physics/readout.hpp"
#include "physics/rover_builder.hpp"
#include "physics/soil.hpp"
#include "physics/terrain_builder.hpp"
#include "sensor_suite.hpp"
#include "text.hpp"

namespace mobmanip::sim {
namespace {

// the ODE world with the world file's gravity (tilted on a slope) and solver settings
physics::WorldHandle make_world(const WorldDescription& world) {
  physics::ode_init_once();
  // quickstep reorders its constraint rows with ODE's process-wide random generator: seeded here, and
  // each Simulation keeps its own generator state across its steps (Impl::step), so that a run depends
  // neither on what ran before it nor on other Simulations stepped in turn in the same process
  dRandSetSeed(static_cast<unsigned long>(world.seed));
  physics::WorldHandle w(dWorldCreate());
  const auto& ph = world.physics;
  const Eigen::Vector3d g = effective_gravity(ph);
  dWorldSetGravity(w.get(), g.x(), g.y(), g.z());
  dWorldSetERP(w.get(), ph.erp);
  dWorldSetCFM(w.get(), ph.cfm);
  dWorldSetQuickStepNumIterations(w.get(), ph.iterations);
  dWorldSetQuickStepW(w.get(), ph.sor);
  dWorldSetContactSurfaceLayer(w.get(), world.contact.surface_layer);
  dWorldSetContactMaxCorrectingVel(w.get(), world.contact.max_correcting_vel);
  dWorldSetAutoDisableFlag(w.get(), 0);
  return w;
}

// the world with the sensors it simulates: the rover's with the world's over them (merge_sensors())
WorldDescription with_rover_sensors(WorldDescription world, const RoverModel& model) {
  world.sensors = merge_sensors(model.sensors, world.sensors);
  return world;
}

RoverModel with_overrides(RoverModel model, const RoverSpawn& spawn) {
  physics::apply_rover_overrides(spawn, model);
  return model;
}

}  // namespace

const char* load_joint_name(int index) {
  static constexpr const char* kNames[kLoadJointCount] = {
      "rocker_left", "rocker_right", "bogie_left", "bogie_right", "differential", "steer_1", "steer_3", "steer_4",
      "steer_6",     "arm_1",        "arm_2",      "arm_3",       "arm_4",        "arm_5",   "arm_6",   "arm_7"};
  return index >= 0 && index < kLoadJointCount ? kNames[index] : "";
}

Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
}

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The members in construction order: each stage is built from those above it (and destroyed before them).
struct Simulation::Impl {
  WorldDescription world;  // with the rover's sensors merged in
  RoverModel model;        // with the world's overrides
  SceneDescription scene;
  physics::WorldHandle ode_world;
  physics::Terrain terrain;
  std::optional<physics::RayCaster> rays;  // only with lidars
  physics::Rover rover;
  physics::ContactStage contacts;
  physics::SoilStage soil;
  physics::Actuators actuators;
  physics::StateReadout readout;
  physics::LoadStage loads;
  SensorSuite sensors;
  RoverCommand command;
  RoverState state;
  StepTiming timing;
  long step_count = 0;
  unsigned long rand_seed = 0;            // ODE's random generator state between this simulation's steps
  SensorImageRenderer* images = nullptr;  // only with cameras
  ScenePoses image_poses;                 // the bodies the cameras see, reused

  Impl(const WorldDescription& w, const RoverModel& m, SensorImageRenderer* image_renderer)
      : world(with_rover_sensors(w, m)),
        model(with_overrides(m, w.rover)),
        ode_world(make_world(world)),
        terrain(world, ode_world.get(), scene, static_cast<int>(model.links.size())),
        rover(physics::build_rover(model, world.rover, terrain, ode_world.get(), world.path)),
        contacts(world, rover, ode_world.get()),
        soil(world, model, rover),
        actuators(model, world.rover, rover),
        readout(model, rover, world.physics),
        loads(model, rover, world.physics.dt),
        sensors(world, model) {
    if (sensors.lidar_count() > 0) rays.emplace(terrain);
    physics::add_rover_to_scene(model, scene);
    scene.rover_bodies = static_cast<int>(scene.body_names.size());
    for (const auto& d : terrain.dynamic_obstacles()) scene.body_names.push_back(d.name);
    start_cameras(image_renderer);
    state.has_soil = !world.soils.empty();
    state.log_loads = world.telemetry_loads;
    read_state();
    command.steer.fill(0.0);
    command.arm_q = state.arm_q;
    command.arm_qd = ArmVector::Zero(state.arm_q.size());
    rand_seed = dRandGetSeed();
  }

  // the renderer of the world's cameras, given its scene (none needed without cameras)
  void start_cameras(SensorImageRenderer* renderer) {
    const std::vector<CameraSensorSpec>& cameras = world.sensors.cameras;
    if (cameras.empty()) return;
    if (!renderer)
      throw InputError(sensor_where(cameras.front().file, cameras.front().line, world.path) + "<camera> " +
                       detail::quote(cameras.front().name) +
                       " needs a renderer: cameras are drawn by the renderer library (mobmanip::render), and "
                       "this program gave the simulation none");
    images = renderer;
    images->begin(scene, cameras, world.path);
  }

  // every scene body's pose now
  void fill_poses(ScenePoses& poses) const {
    const auto& obstacles = terrain.dynamic_obstacles();
    poses.time = state.time;
    poses.bodies.resize(model.links.size() + obstacles.size());
    for (std::size_t l = 0; l < model.links.size(); ++l) poses.bodies[l] = rover.link_pose(static_cast<int>(l));
    for (std::size_t d = 0; d < obstacles.size(); ++d) {
      const dBodyID b = obstacles[d].body;
      poses.bodies[model.links.size() + d] =
          Frame{physics::to_eigen_rotation(dBodyGetRotation(b)), physics::to_eigen(dBodyGetPosition(b))};
    }
    poses.focus = state.body.translation;
    poses.focus_yaw = state.yaw;
  }

  // the images of the cameras due after step_count steps, all of the same poses
  void capture_cameras() {
    bool posed = false;
    for (std::size_t k = 0; k < sensors.camera_count(); ++k) {
      if (!sensors.camera_due(k, step_count)) continue;
      if (!posed) fill_poses(image_poses);
      posed = true;
      sensors.capture_camera(k, state.time, rover.link_pose(sensors.camera_link(k)), image_poses, *images);
    }
  }

  // the state after step_count steps, then the sensors that are due
  void read_state() {
    readout.read(contacts.wheels(), step_count, state);
    if (!soil.empty()) read_soil();
    loads.read(contacts, soil.empty() ? nullptr : &soil.wheels(), state);
    if (sensors.imu_due(step_count)) {
      Eigen::Matrix3d r;
      Eigen::Vector3d v, w;
      physics::link_motion(rover, sensors.imu_link(), r, v, w);
      sensors.sample_imu(state.time, r, v, w);
    }
    sensors.update(step_count, state);
    for (std::size_t k = 0; k < sensors.lidar_count(); ++k)
      if (sensors.lidar_due(k, step_count))
        sensors.scan_lidar(k, state.time, rover.link_pose(sensors.lidar_link(k)), *rays);
    capture_cameras();
    state.sensors = &sensors.readings();
  }

  void read_soil() {
    for (std::size_t i = 0; i < kWheelCount; ++i) {
      const physics::WheelSoil& w = soil.wheels()[i];
      state.wheel_on_soil[i] = w.on_soil;
      state.wheel_sinkage[i] = w.sinkage > 0.0 ? w.sinkage + w.rut : 0.0;
      state.wheel_rut[i] = w.rut;
      state.wheel_slip[i] = w.slip;
      state.wheel_soil_force[i] = w.normal;
    }
  }

  void step() {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    actuators.apply(command, readout.joints().positions(), world.physics.dt);
    soil.locate(rover);
    contacts.collide(rover, terrain, soil.on_soil(), actuators.braking());
    soil.apply(terrain, contacts.wheels());
    const auto t1 = Clock::now();
    dRandSetSeed(rand_seed);
    dWorldQuickStep(ode_world.get(), world.physics.dt);
    rand_seed = dRandGetSeed();
    contacts.clear();
    const auto t2 = Clock::now();
    ++step_count;
    read_state();
    timing.collide_s += std::chrono::duration<double>(t1 - t0).count();
    timing.solve_s += std::chrono::duration<double>(t2 - t1).count();
    timing.state_s += std::chrono::duration<double>(Clock::now() - t2).count();
    timing.contacts += contacts.wheels().contacts;
  }
};

// -------------------------------------------------------------------------------------------------
Simulation::Simulation(const WorldDescription& world, const RoverModel& model) : Simulation(world, model, nullptr) {}

Simulation::Simulation(const WorldDescription& world, const RoverModel& model, SensorImageRenderer* cameras)
    : impl_(std::make_unique<Impl>(world, model, cameras)) {}

Simulation::~Simulation() = default;

void Simulation::set_command(const RoverCommand& command) {
  const Eigen::Index n = impl_->model.arm_dof();
  const Eigen::Index given = command.arm_q.size();
  if ((given != 0 && given != n) || (command.arm_qd.size() != 0 && command.arm_qd.size() != given))
    throw std::invalid_argument("RoverCommand: arm_q has " + std::to_string(given) + " values and arm_qd " +
                                std::to_string(command.arm_qd.size()) + "; the arm has " + std::to_string(n) +
                                " joints (arm_q: one per joint or none; arm_qd: as many as arm_q or none)");
  if (given != 0) {
    impl_->command = command;
    return;
  }
  // no arm targets: the wheels and the steering change, the arm servos keep their targets without feed-forward
  impl_->command.wheel_rate = command.wheel_rate;
  impl_->command.steer = command.steer;
  impl_->command.arm_qd.setZero();
}
void Simulation::step() {
  impl_->step();
}
const RoverState& Simulation::state() const {
  return impl_->state;
}
const SensorReadings& Simulation::sensors() const {
  return impl_->sensors.readings();
}
const RoverModel& Simulation::model() const {
  return impl_->model;
}
const WorldDescription& Simulation::world() const {
  return impl_->world;
}
double Simulation::dt() const {
  return impl_->world.physics.dt;
}
long Simulation::steps() const {
  return impl_->step_count;
}
bool Simulation::finite() const {
  return physics::bodies_finite(impl_->rover);
}
void Simulation::max_speeds(double& linear, double& angular) const {
  physics::max_body_speeds(impl_->rover, linear, angular);
}
const StepTiming& Simulation::timing() const {
  return impl_->timing;
}
double Simulation::joint_position(int joint) const {
  return impl_->readout.joints().positions()[static_cast<std::size_t>(joint)];
}
double Simulation::joint_rate(int joint) const {
  return impl_->readout.joints().rate(joint);
}
Frame Simulation::link_pose(int link) const {
  return impl_->rover.link_pose(link);
}
double Simulation::terrain_height(double x, double y) const {
  return impl_->terrain.height(x, y);
}
double Simulation::soil_surface(double x, double y) const {
  return impl_->soil.surface(impl_->terrain, x, y);
}
const SceneDescription& Simulation::scene() const {
  return impl_->scene;
}

void Simulation::scene_poses(ScenePoses& poses) const {
  impl_->fill_poses(poses);
}

}  // namespace mobmanip::sim
