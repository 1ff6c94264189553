// mobmanip.Frame: a rigid transform (rotation, translation), convertible from and to a 4x4 matrix.

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/operators.h>

#include "bindings.hpp"
#include "mobmanip/dh.hpp"

namespace mobmanip::python {

namespace {

Frame frame_from_matrix(const Eigen::Matrix4d& T) {
  require_finite(T, "frame");
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    throw nb::value_error("frame: the last row of a 4x4 transform must be 0 0 0 1");
  return Frame{T.topLeftCorner<3, 3>(), T.topRightCorner<3, 1>()};
}

Eigen::Matrix4d frame_matrix(const Frame& f) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = f.rotation;
  T.topRightCorner<3, 1>() = f.translation;
  return T;
}

}  // namespace

void bind_frame(nb::module_& m) {
  nb::class_<Frame>(m, "Frame",
                    "A rigid transform: rotation (3x3) and translation (3,), m. Maps child-frame coordinates into "
                    "the parent frame: p_parent = rotation @ p_child + translation. A 4x4 homogeneous matrix "
                    "converts to a Frame wherever one is expected.")
      .def(nb::init<>(), "The identity.")
      .def(
          "__init__",
          [](Frame* self, nb::handle rotation, nb::handle translation) {
            new (self) Frame{array_arg<Eigen::Matrix3d>(rotation, "rotation"),
                             array_arg<Eigen::Vector3d>(translation, "translation")};
          },
          nb::arg("rotation"), nb::arg("translation"), "From a rotation matrix (3x3) and a translation (3,), m.")
      .def(
          "__init__", [](Frame* self, const Eigen::Matrix4d& T) { new (self) Frame(frame_from_matrix(T)); },
          nb::arg("matrix"), "From a 4x4 homogeneous transform.")
      .def_prop_rw(
          "rotation", [](const Frame& f) -> Eigen::Matrix3d { return f.rotation; },
          [](Frame& f, nb::handle r) { f.rotation = array_arg<Eigen::Matrix3d>(r, "rotation"); },
          "Rotation matrix (3x3).")
      .def_prop_rw(
          "translation", [](const Frame& f) -> Eigen::Vector3d { return f.translation; },
          [](Frame& f, nb::handle t) { f.translation = array_arg<Eigen::Vector3d>(t, "translation"); },
          "Translation (3,), m.")
      .def("matrix", &frame_matrix, "The 4x4 homogeneous transform.")
      .def(
          "inverse",
          [](const Frame& f) {
            return Frame{f.rotation.transpose(), -(f.rotation.transpose() * f.translation)};
          },
          "The inverse transform.")
      .def(nb::self * nb::self, "Composition: (a * b) maps b's child frame into a's parent frame.")
      .def("__repr__", [](const Frame& f) {
        const Eigen::Vector3d& t = f.translation;
        return "Frame(translation=[" + std::to_string(t.x()) + ", " + std::to_string(t.y()) + ", " +
               std::to_string(t.z()) + "])";
      });
  nb::implicitly_convertible<Eigen::Matrix4d, Frame>();
}

}  // namespace mobmanip::python
