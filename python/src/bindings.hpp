#pragma once
// The parts of the extension module mobmanip._mobmanip, one binding function per library area, and the
// checks every binding applies to its inputs (Python exceptions naming the argument, never a crash).

#include <nanobind/nanobind.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

namespace mobmanip::sim {
struct RoverState;
}

namespace mobmanip::python {

namespace nb = nanobind;

void bind_errors(nb::module_& m);      // errors.cpp: the package's exception types
void bind_frame(nb::module_& m);       // mobmanip.Frame, used by every part below
void bind_kinematics(nb::module_& m);  // the arm: DH and general chains, FK, Jacobians, IK, lines
void bind_mobile(nb::module_& m);      // the 6-wheel model, ICR and Ackermann, stability
void bind_sensors(nb::module_& m);     // bind_sensors.cpp: SensorReadings, lidar scans, camera images
void bind_sim(nb::module_& m);         // worlds, rovers, the simulator, runs
/// The loads of RoverState (bind_sensors.cpp): motor torques, contact forces, joint reactions.
void def_state_loads(nb::class_<sim::RoverState>& state);
void bind_render(nb::module_& m);  // off-screen frames as arrays

/// `a` as a column vector of doubles (N,): the per-wheel and per-side arrays of the library.
template <typename T, std::size_t N>
Eigen::Matrix<double, static_cast<int>(N), 1> column(const std::array<T, N>& a) {
  Eigen::Matrix<double, static_cast<int>(N), 1> v;
  for (std::size_t i = 0; i < N; ++i) v[static_cast<Eigen::Index>(i)] = static_cast<double>(a[i]);
  return v;
}

/// `v` as a std::array: the inverse of column().
template <int N>
std::array<double, static_cast<std::size_t>(N)> array_of(const Eigen::Matrix<double, N, 1>& v) {
  std::array<double, static_cast<std::size_t>(N)> a{};
  for (int i = 0; i < N; ++i) a[static_cast<std::size_t>(i)] = v[i];
  return a;
}

/// `a` as an (N, 3) row-major matrix, one point or vector a row: the per-wheel points and forces.
template <std::size_t N>
Eigen::Matrix<double, static_cast<int>(N), 3, Eigen::RowMajor> rows(const std::array<Eigen::Vector3d, N>& a) {
  Eigen::Matrix<double, static_cast<int>(N), 3, Eigen::RowMajor> p;
  for (std::size_t i = 0; i < N; ++i) p.row(static_cast<Eigen::Index>(i)) = a[i].transpose();
  return p;
}

/// Raises ValueError "NAME: not finite (VALUE at index I)" unless every entry of `x` is finite.
template <typename Derived>
void require_finite(const Eigen::DenseBase<Derived>& x, const char* name) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double v = static_cast<double>(x.derived().data()[i]);
    if (!std::isfinite(v))
      throw nb::value_error(
          (std::string(name) + ": not finite (" + std::to_string(v) + " at index " + std::to_string(i) + ")").c_str());
  }
}

/// Raises ValueError "NAME: not finite (VALUE)" unless `v` is finite.
inline void require_finite(double v, const char* name) {
  if (!std::isfinite(v))
    throw nb::value_error((std::string(name) + ": not finite (" + std::to_string(v) + ")").c_str());
}

/// str(value), as Python writes it.
inline std::string text_of(nb::handle value) {
  PyObject* text = PyObject_Str(value.ptr());
  if (!text) throw nb::python_error();
  return nb::steal<nb::str>(text).c_str();
}

/// \brief `value` as the Eigen type T: an array of T's shape as it is, anything numpy.asarray takes (a list,
/// a tuple) through it. Raises TypeError "NAME: expected numbers, got TYPE" for what is not numbers,
/// ValueError "NAME: expected shape ..., got shape ..." for a wrong shape, and the not-finite error above.
template <typename T>
T array_arg(nb::handle value, const char* name) {
  T out;
  if (!nb::try_cast<T>(value, out)) {
    nb::object array;
    try {
      array = nb::module_::import_("numpy").attr("asarray")(value, nb::arg("dtype") = "float64");
    } catch (nb::python_error&) {
      throw nb::type_error(
          (std::string(name) + ": expected numbers, got " + text_of(value.type().attr("__name__"))).c_str());
    }
    if (!nb::try_cast<T>(array, out)) {
      const std::string want = T::RowsAtCompileTime == Eigen::Dynamic ? "(n,)"
                               : T::ColsAtCompileTime == 1 ? "(" + std::to_string(T::RowsAtCompileTime) + ",)"
                                                           : "(" + std::to_string(T::RowsAtCompileTime) + ", " +
                                                                 std::to_string(T::ColsAtCompileTime) + ")";
      throw nb::value_error(
          (std::string(name) + ": expected shape " + want + ", got shape " + text_of(array.attr("shape"))).c_str());
    }
  }
  require_finite(out, name);
  return out;
}

}  // namespace mobmanip::python
