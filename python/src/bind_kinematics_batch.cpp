// Batched FK, Jacobians and IK: numpy arrays in and out, loops in C++ without the GIL. The paper's arm's FK
// goes through the SIMD kernel of paper_arm_batch.hpp, chunk by chunk (the transposes stay in cache).

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "bind_kinematics.hpp"
#include "bindings.hpp"
#include "mobmanip/ik.hpp"
#include "mobmanip/joint_chain.hpp"
#include "mobmanip/paper_arm_batch.hpp"

namespace mobmanip::python {

namespace {

using InArray = nb::ndarray<const double, nb::c_contig, nb::device::cpu>;

/// A checked input array: N rows of `width` float64 each (C order), kept alive by `array`.
struct Rows {
  InArray array;
  const double* data = nullptr;
  std::size_t n = 0;
};

std::string shape_text(const std::vector<std::size_t>& inner) {
  std::string s = "(N";
  for (std::size_t d : inner) s += ", " + std::to_string(d);
  return s + ")";
}

/// `value` as a numpy array (numpy.asarray); TypeError naming NAME when numpy cannot take it.
nb::object any_array(nb::handle value, const char* name) {
  try {
    return nb::module_::import_("numpy").attr("asarray")(value);
  } catch (nb::python_error&) {
    throw nb::type_error(
        (std::string(name) + ": expected an array of numbers, got " + text_of(value.type().attr("__name__"))).c_str());
  }
}

/// \brief `value` as N x inner float64 rows: a C-contiguous float64 array as it is, other real arrays and
/// sequences through numpy.ascontiguousarray. TypeError for non-real dtypes, ValueError for a wrong shape or
/// a non-finite entry, each naming NAME.
Rows rows_arg(nb::handle value, const std::vector<std::size_t>& inner, const char* name) {
  Rows r;
  if (!nb::try_cast(value, r.array, false)) {
    const nb::module_ np = nb::module_::import_("numpy");
    nb::object a = any_array(value, name);
    const std::string kind = nb::cast<std::string>(a.attr("dtype").attr("kind"));
    if (kind != "b" && kind != "i" && kind != "u" && kind != "f")
      throw nb::type_error((std::string(name) + ": expected a float64 array " + shape_text(inner) + ", got dtype " +
                            text_of(a.attr("dtype")))
                               .c_str());
    a = np.attr("ascontiguousarray")(a, nb::arg("dtype") = "float64");
    if (!nb::try_cast(a, r.array, false)) throw nb::type_error((std::string(name) + ": not a CPU array").c_str());
  }
  bool shape_ok = r.array.ndim() == inner.size() + 1;
  for (std::size_t d = 0; shape_ok && d < inner.size(); ++d) shape_ok = r.array.shape(d + 1) == inner[d];
  if (!shape_ok) {
    std::string got = "(";
    for (std::size_t d = 0; d < r.array.ndim(); ++d) got += (d ? ", " : "") + std::to_string(r.array.shape(d));
    got += r.array.ndim() == 1 ? ",)" : ")";
    throw nb::value_error((std::string(name) + ": expected shape " + shape_text(inner) + ", got shape " + got).c_str());
  }
  r.data = r.array.data();
  r.n = r.array.ndim() ? r.array.shape(0) : 0;
  std::size_t width = 1;
  for (std::size_t d : inner) width *= d;
  const std::size_t total = r.n * width;
  for (std::size_t i = 0; i < total; ++i) {
    if (!std::isfinite(r.data[i]))
      throw nb::value_error((std::string(name) + ": not finite (" + std::to_string(r.data[i]) + " at row " +
                             std::to_string(i / width) + ", entry " + std::to_string(i % width) + ")")
                                .c_str());
  }
  return r;
}

/// \brief A new numpy array of `shape` and its data (uninitialised; filled by the caller). numpy allocates it:
/// its allocator asks for huge pages on Linux, so the first writes into a large result do not fault on every
/// 4 kB page (a fresh buffer of 100 MB costs several times the FK itself otherwise).
template <class T>
struct OutArray {
  nb::object array;
  T* data = nullptr;
};

template <class T>
OutArray<T> new_array(std::initializer_list<std::size_t> shape) {
  nb::list dims;
  for (std::size_t d : shape) dims.append(d);
  OutArray<T> out;
  out.array =
      nb::module_::import_("numpy").attr("empty")(nb::tuple(dims), std::is_same_v<T, double> ? "float64" : "int32");
  out.data = nb::cast<nb::ndarray<T, nb::c_contig, nb::device::cpu>>(out.array).data();
  return out;
}

int dof_of(const PaperArm&) {
  return 5;
}
int dof_of(const DhChain<5>&) {
  return 5;
}
int dof_of(const JointChain& c) {
  return c.dof();
}

/// Row k of `rows` as the model's joint vector.
template <class Model>
typename Model::JointVector row_q(const Model& model, const double* rows, std::size_t k) {
  const int n = dof_of(model);
  typename Model::JointVector q = Model::JointVector::Zero(n);
  for (int i = 0; i < n; ++i) q[i] = rows[k * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)];
  return q;
}

/// Writes a frame into positions row k (3) and rotations row k (3x3, row-major).
void store_frame(const Frame& f, double* p, double* R, std::size_t k) {
  for (int r = 0; r < 3; ++r) {
    p[3 * k + static_cast<std::size_t>(r)] = f.translation[r];
    for (int c = 0; c < 3; ++c) R[9 * k + static_cast<std::size_t>(3 * r + c)] = f.rotation(r, c);
  }
}

const char* const kFkBatchDoc =
    "Tool poses of N configurations q (rad or m, float64 (N, dof)): (positions (N, 3) m, rotations (N, 3, 3)), "
    "model reference frame; row k equals tool_pose(q[k]). Loops in C++ without the GIL.";

/// fk_batch of a general model (DhChain, JointChain): one tool_pose per row.
template <class Model>
void def_fk_batch(nb::module_& m) {
  m.def(
      "fk_batch",
      [](const Model& model, nb::handle q) {
        const std::size_t n = static_cast<std::size_t>(dof_of(model));
        const Rows rows = rows_arg(q, {n}, "q");
        OutArray<double> p = new_array<double>({rows.n, 3}), R = new_array<double>({rows.n, 3, 3});
        {
          nb::gil_scoped_release release;
          for (std::size_t k = 0; k < rows.n; ++k)
            store_frame(model.tool_pose(row_q(model, rows.data, k)), p.data, R.data, k);
        }
        return std::make_tuple(p.array, R.array);
      },
      nb::arg("model"), nb::arg("q"), kFkBatchDoc);
}

/// jacobian_batch of any model: (N, 6, dof), each the geometric Jacobian of jacobian(q[k]).
template <class Model>
void def_jacobian_batch(nb::module_& m) {
  m.def(
      "jacobian_batch",
      [](const Model& model, nb::handle q) {
        const std::size_t n = static_cast<std::size_t>(dof_of(model));
        const Rows rows = rows_arg(q, {n}, "q");
        OutArray<double> J = new_array<double>({rows.n, 6, n});
        {
          nb::gil_scoped_release release;
          double* out = J.data;
          for (std::size_t k = 0; k < rows.n; ++k) {
            Frame pose;
            typename Model::Jacobian Jk;
            model.pose_and_jacobian(row_q(model, rows.data, k), pose, Jk);
            for (std::size_t r = 0; r < 6; ++r) {
              for (std::size_t c = 0; c < n; ++c)
                out[(k * 6 + r) * n + c] = Jk(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
            }
          }
        }
        return J.array;
      },
      nb::arg("model"), nb::arg("q"),
      "Geometric Jacobians of N configurations q (float64 (N, dof)): shape (N, 6, dof), rows linear velocity then "
      "angular velocity (model reference frame); entry k equals jacobian(q[k]). Loops in C++ without the GIL.");
}

/// \brief solve_ik_batch of any model: targets (N, 4, 4) transforms or (N, 3) positions (task Position),
/// q0 (dof,) shared or (N, dof) per target.
template <class Model>
void def_ik_batch(nb::module_& m) {
  m.def(
      "solve_ik_batch",
      [](const Model& model, nb::handle targets, nb::handle q0, std::optional<IkTask> task, const IkOptions* options) {
        const IkOptions o = ik_options(options, task);
        const std::size_t n = static_cast<std::size_t>(dof_of(model));
        const nb::object t_array = any_array(targets, "targets");
        const bool positions = nb::cast<std::size_t>(t_array.attr("ndim")) == 2;
        if (positions && o.task != IkTask::Position)
          throw nb::value_error("targets: positions (N, 3) are targets of IkTask.Position only; give (N, 4, 4)");
        const Rows t = positions ? rows_arg(t_array, {3}, "targets") : rows_arg(t_array, {4, 4}, "targets");
        for (std::size_t k = 0; !positions && k < t.n; ++k) {
          const double* last = t.data + 16 * k + 12;
          const double off = std::fabs(last[0]) + std::fabs(last[1]) + std::fabs(last[2]) + std::fabs(last[3] - 1.0);
          if (off > 1e-9)
            throw nb::value_error(("targets[" + std::to_string(k) + "]: the last row must be 0 0 0 1").c_str());
        }
        const nb::object q_array = any_array(q0, "q0");
        const bool shared = nb::cast<std::size_t>(q_array.attr("ndim")) == 1;
        const Rows q = shared ? rows_arg(q_array.attr("reshape")(1, -1), {n}, "q0") : rows_arg(q_array, {n}, "q0");
        if (!shared && q.n != t.n)
          throw nb::value_error(
              ("q0: " + std::to_string(q.n) + " seeds for " + std::to_string(t.n) + " targets").c_str());
        OutArray<double> qs = new_array<double>({t.n, n});
        OutArray<std::int32_t> status = new_array<std::int32_t>({t.n}), iterations = new_array<std::int32_t>({t.n});
        {
          nb::gil_scoped_release release;
          for (std::size_t k = 0; k < t.n; ++k) {
            Frame target;
            const double* tk = t.data + (positions ? 3 : 16) * k;
            if (positions) {
              target.translation = Eigen::Map<const Eigen::Vector3d>(tk);
            } else {
              const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> T(tk);
              target = Frame{T.topLeftCorner<3, 3>(), T.topRightCorner<3, 1>()};
            }
            const auto r = solve_ik(model, target, row_q(model, q.data, shared ? 0 : k), o);
            for (std::size_t i = 0; i < n; ++i) qs.data[k * n + i] = r.q[static_cast<Eigen::Index>(i)];
            status.data[k] = static_cast<std::int32_t>(r.status);
            iterations.data[k] = r.iterations;
          }
        }
        return std::make_tuple(qs.array, status.array, iterations.array);
      },
      nb::arg("model"), nb::arg("targets"), nb::arg("q0"), nb::arg("task").none() = nb::none(),
      nb::arg("options").none() = nb::none(),
      "solve_ik for N targets: transforms (N, 4, 4) or, for task Position, positions (N, 3) m; seeds q0 (dof,) for "
      "all or (N, dof) one per target. Returns (q (N, dof), status (N,) int32 of IkStatus values, iterations (N,) "
      "int32); row k equals solve_ik(model, targets[k], q0[k], task, options). Loops in C++ without the GIL.");
}

}  // namespace

void bind_kinematics_batch(nb::module_& m) {
  m.def(
      "fk_batch",
      [](const PaperArm& arm, nb::handle q) {
        const Rows rows = rows_arg(q, {5}, "q");
        OutArray<double> p = new_array<double>({rows.n, 3}), R = new_array<double>({rows.n, 3, 3});
        {
          nb::gil_scoped_release release;
          constexpr std::size_t kChunk = 1024;  // a multiple of the kernel's block of 8
          PaperArmBatch batch;
          batch.resize(kChunk);
          double* pp = p.data;
          double* Rp = R.data;
          for (std::size_t k0 = 0; k0 < rows.n; k0 += kChunk) {
            const std::size_t len = std::min(kChunk, rows.n - k0);
            if (len != batch.size()) batch.resize(len);
            const double* in = rows.data + 5 * k0;
            for (std::size_t k = 0; k < len; ++k) {
              for (int i = 0; i < 5; ++i) batch.q[i][k] = in[5 * k + static_cast<std::size_t>(i)];
            }
            tool_poses(arm, batch);
            for (std::size_t k = 0; k < len; ++k) {
              for (int i = 0; i < 3; ++i) pp[3 * (k0 + k) + static_cast<std::size_t>(i)] = batch.p[i][k];
              for (int i = 0; i < 9; ++i) Rp[9 * (k0 + k) + static_cast<std::size_t>(i)] = batch.R[i][k];
            }
          }
        }
        return std::make_tuple(p.array, R.array);
      },
      nb::arg("arm"), nb::arg("q"),
      "Tool poses of N configurations of the paper's arm, q float64 (N, 5) rad: (positions (N, 3) m, rotations "
      "(N, 3, 3)), arm base frame, by the SIMD closed form of paper_arm_batch.hpp (equal to tool_pose(q[k]) within "
      "1e-15). Loops in C++ without the GIL.");
  def_fk_batch<DhChain<5>>(m);
  def_fk_batch<JointChain>(m);
  def_jacobian_batch<PaperArm>(m);
  def_jacobian_batch<DhChain<5>>(m);
  def_jacobian_batch<JointChain>(m);
  def_ik_batch<PaperArm>(m);
  def_ik_batch<DhChain<5>>(m);
  def_ik_batch<JointChain>(m);
}

}  // namespace mobmanip::python
