// What a controller measures: mobmanip.SensorReadings (the world's <sensors>), its lidar scans and camera
// images, and the loads of RoverState (joint reactions, motor torques, contact forces).

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include "bindings.hpp"
#include "mobmanip/sim/sensors.hpp"
#include "mobmanip/sim/simulation.hpp"

namespace mobmanip::python {

namespace {

using Image = nb::ndarray<nb::numpy, std::uint8_t, nb::shape<-1, -1, 3>>;
using Depth = nb::ndarray<nb::numpy, float, nb::shape<-1, -1>>;
using Ranges = nb::ndarray<nb::numpy, double, nb::shape<-1, -1>>;

// a numpy array of `shape` owning a copy of `values`
template <typename Array, typename T>
Array copy_array(const std::vector<T>& values, std::initializer_list<std::size_t> shape) {
  auto* data = new T[values.size()];
  if (!values.empty()) std::memcpy(data, values.data(), values.size() * sizeof(T));
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  return Array(data, shape, owner);
}

void bind_sample_time(nb::module_& m) {
  using T = sim::SampleTime;
  nb::class_<T>(m, "SampleTime", "When a group of sensor readings was last sampled.")
      .def_ro("present", &T::present, "The world declares this sensor.")
      .def_ro("time", &T::time, "s, sim time of the last sample (nan: none yet).")
      .def_ro("samples", &T::samples, "Samples so far.")
      .def("__repr__", [](const T& t) {
        return std::string("SampleTime(present=") + (t.present ? "True" : "False") +
               ", time=" + std::to_string(t.time) + ", samples=" + std::to_string(t.samples) + ")";
      });
}

void bind_scan_and_image(nb::module_& m) {
  using L = sim::LidarScan;
  nb::class_<L>(m, "LidarScan", "One lidar's last scan (docs/world-format.md, <lidar>).")
      .def_ro("name", &L::name)
      .def_ro("sample", &L::sample)
      .def_ro("channels", &L::channels)
      .def_ro("beams", &L::beams)
      .def_ro("pose", &L::pose, "Sensor frame -> world at the sample (the rays' origin and axes).")
      .def_prop_ro(
          "ranges",
          [](const L& s) {
            return copy_array<Ranges>(s.ranges,
                                      {static_cast<std::size_t>(s.channels), static_cast<std::size_t>(s.beams)});
          },
          nb::rv_policy::move,
          "m, (channels, beams): the distance along each ray to the nearest surface; inf: no return.");
  using C = sim::CameraImage;
  nb::class_<C>(m, "CameraImage", "One camera's last image (docs/world-format.md, <camera>).")
      .def_ro("name", &C::name)
      .def_ro("sample", &C::sample)
      .def_ro("width", &C::width)
      .def_ro("height", &C::height)
      .def_ro("pose", &C::pose, "Camera frame -> world at the sample (looking along +x, +z up).")
      .def_prop_ro(
          "rgb",
          [](const C& c) {
            return copy_array<Image>(c.rgb, {static_cast<std::size_t>(c.height), static_cast<std::size_t>(c.width), 3});
          },
          nb::rv_policy::move, "(height, width, 3) uint8, top row first.")
      .def_prop_ro(
          "depth",
          [](const C& c) -> nb::object {
            if (c.depth.empty()) return nb::none();
            return nb::cast(
                copy_array<Depth>(c.depth, {static_cast<std::size_t>(c.height), static_cast<std::size_t>(c.width)}),
                nb::rv_policy::move);
          },
          "m, (height, width) float32 along the camera's +x; inf: no return; None for a camera without depth.");
}

void bind_readings(nb::module_& m) {
  using R = sim::SensorReadings;
  nb::class_<R>(m, "SensorReadings",
                "What the world's <sensors> report (docs/world-format.md): the last sample of each, held until the "
                "next, each group with its SampleTime (present False for a sensor the world lacks). A copy.")
      .def_ro("imu_sample", &R::imu_sample)
      .def_ro("accel", &R::accel, "m/s^2, IMU frame: specific force, (0, 0, +g) at rest on level ground (3,).")
      .def_ro("gyro", &R::gyro, "rad/s, IMU frame (3,).")
      .def_ro("encoder_sample", &R::encoder_sample)
      .def_prop_ro(
          "wheel_ticks",
          [](const R& r) {
            Eigen::Matrix<std::int64_t, kWheelCount, 1> t;
            for (int i = 0; i < kWheelCount; ++i) t[i] = r.wheel_ticks[static_cast<std::size_t>(i)];
            return t;
          },
          "Accumulated encoder ticks since the start (6,) int64.")
      .def_prop_ro(
          "wheel_angle", [](const R& r) { return column(r.wheel_angle); }, "rad, from the ticks (6,).")
      .def_prop_ro(
          "wheel_rate", [](const R& r) { return column(r.wheel_rate); },
          "rad/s, tick difference over the sample interval (6,).")
      .def_ro("steer_sample", &R::steer_sample)
      .def_prop_ro(
          "steer", [](const R& r) { return column(r.steer); }, "rad, steering angles, 0 for fixed wheels (6,).")
      .def_ro("suspension_sample", &R::suspension_sample)
      .def_prop_ro(
          "rocker", [](const R& r) { return column(r.rocker); }, "rad, rocker angles (left, right).")
      .def_prop_ro(
          "bogie", [](const R& r) { return column(r.bogie); }, "rad, bogie angles (left, right).")
      .def_ro("arm_sample", &R::arm_sample)
      .def_prop_ro(
          "arm_q", [](const R& r) -> Eigen::VectorXd { return r.arm_q; }, "rad, one per arm joint.")
      .def_ro("wheel_force_sample", &R::wheel_force_sample)
      .def_prop_ro(
          "wheel_force", [](const R& r) { return rows(r.wheel_force); },
          "N, base_link frame: each wheel's contact force (6x3).")
      .def_ro("force_torque_sample", &R::force_torque_sample)
      .def_ro("ft_force", &R::ft_force, "N, the force-torque joint's child link frame (3,).")
      .def_ro("ft_torque", &R::ft_torque, "N m, about the joint's anchor, child link frame (3,).")
      .def_ro("lidars", &R::lidars, "One LidarScan per <lidar>, in the world file's order.")
      .def_ro("cameras", &R::cameras, "One CameraImage per <camera>, in the world file's order.")
      .def(
          "lidar",
          [](const R& r, const std::string& name) -> const sim::LidarScan& {
            for (const sim::LidarScan& s : r.lidars)
              if (s.name == name) return s;
            throw nb::key_error(("lidar: no lidar named '" + name + "'").c_str());
          },
          nb::arg("name"), nb::rv_policy::copy, "The scan of the lidar of this name (KeyError if none).")
      .def(
          "camera",
          [](const R& r, const std::string& name) -> const sim::CameraImage& {
            for (const sim::CameraImage& c : r.cameras)
              if (c.name == name) return c;
            throw nb::key_error(("camera: no camera named '" + name + "'").c_str());
          },
          nb::arg("name"), nb::rv_policy::copy, "The image of the camera of this name (KeyError if none).");
}

}  // namespace

void bind_sensors(nb::module_& m) {
  bind_sample_time(m);
  bind_scan_and_image(m);
  bind_readings(m);
}

void def_state_loads(nb::class_<sim::RoverState>& state) {
  using S = sim::RoverState;
  state
      .def_prop_ro(
          "wheel_motor_torque", [](const S& s) { return column(s.wheel_motor_torque); },
          "N m, each drive motor's torque on its wheel about the axle, positive drives forward (6,).")
      .def_prop_ro(
          "wheel_contact_force", [](const S& s) { return rows(s.wheel_contact_force); },
          "N, world: the ground's and obstacles' force on each wheel (6x3).")
      .def_prop_ro(
          "wheel_normal_force", [](const S& s) { return column(s.wheel_normal_force); },
          "N, the normal forces of each wheel's contacts summed, 0 in the air (6,).")
      .def_prop_ro(
          "joint_loads",
          [](const S& s) {
            nb::dict loads;
            for (int k = 0; k < sim::kLoadJointCount; ++k) {
              const sim::JointLoad& l = s.joint_loads[static_cast<std::size_t>(k)];
              if (!l.present) continue;
              nb::dict d;
              d["force"] = Eigen::Vector3d(l.force);
              d["torque"] = Eigen::Vector3d(l.torque);
              d["axis"] = Eigen::Vector3d(l.axis);
              d["axial_torque"] = l.axial_torque();
              d["moment"] = l.moment();
              loads[sim::load_joint_name(k)] = d;
            }
            return loads;
          },
          "The reaction of each load joint the rover has, by name (rocker_left .. arm_N): a dict of force (N) "
          "and torque (N m, about the anchor), both in the child link frame, the joint axis, axial_torque "
          "(the motor's) and moment (the bending moment the bearings carry). docs/simulator.md, Loads.");
}

}  // namespace mobmanip::python
