// URDF + meshes -> RoverModel. A light tinyxml2 pass over the text (urdf_index.cpp) gives line numbers and
// checks the joint tree and every number before urdfdom parses the robot; here links and joints are read
// from urdfdom's model and checked (sizes, origins, inertias), meshes come from mesh_import.cpp, and the
// semantic parts (joint roles, the arm's DH chain, the wheel layout) from rover_parts.cpp.
#include "mobmanip/sim/model_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "mesh_import.hpp"
#include "mobmanip/sim/link_tree.hpp"
#include "rover_parts.hpp"
#include "urdf_index.hpp"
#include "urdf_source.hpp"

namespace mobmanip::sim {
namespace {

namespace fs = std::filesystem;
using urdf_detail::derive_rover_parts;
using urdf_detail::format_number;
using urdf_detail::format_vector;
using urdf_detail::GeometryLines;
using urdf_detail::in_quotes;
using urdf_detail::load_mesh;
using urdf_detail::resolve_mesh_path;
using urdf_detail::scan_urdf;
using urdf_detail::Source;
using urdf_detail::XmlIndex;

// ---- urdfdom ----------------------------------------------------------------------------------------------

/// Collects urdfdom's console_bridge errors while it parses, instead of printing them.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) first_error_ = text;
  }
  const std::string& first_error() const { return first_error_; }

 private:
  std::string first_error_;
};

Frame to_frame(const urdf::Pose& pose) {
  Frame f;
  f.translation = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  f.rotation = q.normalized().toRotationMatrix();
  return f;
}

// ---- checks ---------------------------------------------------------------------------------------------

/// True when x is a size a model may have, in [kMinModelSize, kMaxModelSize] (false for NaN).
bool is_model_size(double x) {
  return x >= kMinModelSize && x <= kMaxModelSize;
}
bool is_model_size(const Eigen::Vector3d& v) {
  return is_model_size(v.x()) && is_model_size(v.y()) && is_model_size(v.z());
}

/// "[1e-06, 10000] m", for messages.
std::string size_range() {
  return "[" + format_number(kMinModelSize) + ", " + format_number(kMaxModelSize) + "] m";
}

/// An <origin> within kMaxModelOffset; `what` names it ("link 'x': <collision> <origin>").
void check_origin(const Frame& f, const Source& src, int line, const std::string& what) {
  if (!(f.translation.cwiseAbs().maxCoeff() <= kMaxModelOffset))
    src.fail(line, what + " xyz " + format_vector(f.translation) + " m is out of range: x, y and z must be within +-" +
                       format_number(kMaxModelOffset) + " m");
}

void check_inertial(const Inertial& in, const Source& src, int mass_line, int line, const std::string& owner) {
  if (!(in.mass > 0.0)) src.fail(mass_line, owner + ": mass must be positive, is " + format_number(in.mass) + " kg");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(in.inertia, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  if (!(moments[0] > 0.0))
    src.fail(line,
             owner + ": inertia is not positive definite (principal moments " + format_vector(moments) + " kg m^2)");
  const double tolerance = 1e-9 * moments.sum();
  if (moments[0] + moments[1] < moments[2] - tolerance)
    src.fail(line, owner + ": inertia violates the triangle inequality (principal moments " + format_vector(moments) +
                       " kg m^2: the two smaller sum to less than the largest)");
}

// ---- the loader ---------------------------------------------------------------------------------------

class Loader {
 public:
  explicit Loader(const std::string& path) : src_{path} {}

  RoverModel load() {
    const std::string text = read_text();
    index_ = scan_urdf(src_, text);
    urdf::ModelInterfaceSharedPtr urdf;
    {
      CapturedLog log;
      try {
        urdf = urdf::parseURDF(text);
      } catch (const std::exception& e) {
        src_.fail(0, std::string("urdfdom: ") + e.what());
      }
      if (!urdf) {
        const std::string& reason = log.first_error();
        src_.fail(line_of_bracketed_name(reason),
                  "urdfdom rejected the file: " + (reason.empty() ? "no reason given" : reason));
      }
    }
    model_.urdf_path = src_.file;
    urdf_dir_ = fs::absolute(fs::path(src_.file)).parent_path();
    read_links(*urdf);
    read_joints(*urdf);
    // link poses at the zero configuration, body frame; the totals over the whole tree
    const LinkTree tree(model_);
    LinkTreeData zero(tree);
    forward_kinematics(tree, zero);
    const CompositeInertial whole = composite_inertial(tree, zero);
    model_.total_mass = whole.mass;
    model_.com_zero = whole.com;
    derive_rover_parts(src_, index_, zero.pose, model_);
    return std::move(model_);
  }

 private:
  std::string read_text() const {
    std::ifstream in(src_.file, std::ios::binary);
    if (!in) src_.fail(0, "cannot open the URDF file");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  int link_line(const std::string& name) const { return index_.line_of_link(name); }
  int joint_line(const std::string& name) const { return index_.line_of_joint(name); }

  /// urdfdom names elements as "[name]": the line of the first bracketed joint or link name, or 0.
  int line_of_bracketed_name(const std::string& message) const {
    for (std::size_t open = message.find('['); open != std::string::npos; open = message.find('[', open + 1)) {
      const std::size_t close = message.find(']', open);
      if (close == std::string::npos) break;
      const std::string name = message.substr(open + 1, close - open - 1);
      if (const int line = joint_line(name)) return line;
      if (const int line = link_line(name)) return line;
    }
    return 0;
  }

  Geometry read_geometry(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& link_name,
                         const char* kind, const GeometryLines& lines) {
    const std::string owner = "link " + in_quotes(link_name);
    Geometry out;
    out.origin = to_frame(origin);
    check_origin(out.origin, src_, lines.origin, owner + ": <" + kind + "> <origin>");
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(g);
        out.type = GeometryType::Box;
        out.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        if (!is_model_size(out.box_size))
          src_.fail(lines.shape, owner + ": <box> size " + format_vector(out.box_size) +
                                     " m is out of range: each side must be in " + size_range());
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
        out.type = GeometryType::Cylinder;
        out.radius = cylinder.radius;
        out.length = cylinder.length;
        if (!(is_model_size(out.radius) && is_model_size(out.length)))
          src_.fail(lines.shape, owner + ": <cylinder> radius " + format_number(out.radius) + " m, length " +
                                     format_number(out.length) + " m: both must be in " + size_range());
        break;
      }
      case urdf::Geometry::SPHERE: {
        out.type = GeometryType::Sphere;
        out.radius = static_cast<const urdf::Sphere&>(g).radius;
        if (!is_model_size(out.radius))
          src_.fail(lines.shape, owner + ": <sphere> radius " + format_number(out.radius) +
                                     " m is out of range: it must be in " + size_range());
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        out.type = GeometryType::Mesh;
        out.mesh = mesh_index(m, link_name, lines.shape);
        break;
      }
    }
    return out;
  }

  int mesh_index(const urdf::Mesh& m, const std::string& link_name, int line) {
    const std::string owner = "link " + in_quotes(link_name);
    const fs::path path = resolve_mesh_path(m.filename, urdf_dir_, src_, line, owner);
    const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
    if (!is_model_size(Eigen::Vector3d(scale.cwiseAbs())))
      src_.fail(line, owner + ": <mesh> scale " + format_vector(scale) +
                          " is out of range: each |factor| must be in [" + format_number(kMinModelSize) + ", " +
                          format_number(kMaxModelSize) + "]");
    std::ostringstream key_text;
    key_text.precision(17);
    key_text << path.string() << "|" << scale.x() << " " << scale.y() << " " << scale.z();
    const std::string key = key_text.str();
    const auto it = mesh_cache_.find(key);
    if (it != mesh_cache_.end()) return it->second;
    model_.meshes.push_back(load_mesh(path, scale, src_, line, owner));
    const int index = static_cast<int>(model_.meshes.size()) - 1;
    mesh_cache_[key] = index;
    return index;
  }

  void read_links(const urdf::ModelInterface& urdf) {
    for (const std::string& name : index_.links_topological) {
      const urdf::LinkConstSharedPtr ul = urdf.getLink(name);
      if (!ul) src_.fail(link_line(name), "link " + in_quotes(name) + " is missing from urdfdom's model");
      Link l;
      l.name = name;
      const std::string owner = "link " + in_quotes(name);
      if (!ul->inertial) src_.fail(link_line(name), owner + " has no <inertial> (mass and inertia are required)");
      const urdf::Inertial& in = *ul->inertial;
      const Frame inertial_frame = to_frame(in.origin);
      check_origin(inertial_frame, src_, XmlIndex::line_or(index_.inertial_origin_line, name, link_line(name)),
                   owner + ": <inertial> <origin>");
      Eigen::Matrix3d inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      l.inertial.mass = in.mass;
      l.inertial.com = inertial_frame.translation;
      l.inertial.inertia = inertial_frame.rotation * inertia * inertial_frame.rotation.transpose();
      const auto mass_line = index_.mass_line.find(name);
      const auto inertia_line = index_.inertia_line.find(name);
      check_inertial(l.inertial, src_, mass_line == index_.mass_line.end() ? link_line(name) : mass_line->second,
                     inertia_line == index_.inertia_line.end() ? link_line(name) : inertia_line->second, owner);
      for (std::size_t k = 0; k < ul->visual_array.size(); ++k) {
        const auto& v = ul->visual_array[k];
        if (!v || !v->geometry) continue;
        Geometry g =
            read_geometry(*v->geometry, v->origin, name, "visual", index_.geometry_lines(index_.visual_lines, name, k));
        if (v->material)
          g.rgba =
              Eigen::Vector4f(v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a);
        l.visuals.push_back(g);
      }
      for (std::size_t k = 0; k < ul->collision_array.size(); ++k) {
        const auto& c = ul->collision_array[k];
        if (!c || !c->geometry) continue;
        const GeometryLines lines = index_.geometry_lines(index_.collision_lines, name, k);
        l.collisions.push_back(read_geometry(*c->geometry, c->origin, name, "collision", lines));
      }
      model_.links.push_back(std::move(l));
    }
  }

  void read_joints(const urdf::ModelInterface& urdf) {
    for (std::size_t k = 0; k < index_.joints_topological.size(); ++k) {
      const std::string& name = index_.joints_topological[k];
      const urdf::JointConstSharedPtr uj = urdf.getJoint(name);
      const std::string owner = "joint " + in_quotes(name);
      if (!uj) src_.fail(joint_line(name), owner + " is missing from urdfdom's model");
      Joint j;
      j.name = name;
      switch (uj->type) {
        case urdf::Joint::REVOLUTE: j.type = JointType::Revolute; break;
        case urdf::Joint::CONTINUOUS: j.type = JointType::Continuous; break;
        case urdf::Joint::PRISMATIC: j.type = JointType::Prismatic; break;
        case urdf::Joint::FIXED: j.type = JointType::Fixed; break;
        default:
          src_.fail(joint_line(name), owner + ": only fixed, revolute, continuous and prismatic joints are supported");
      }
      j.parent_link = model_.link_index(uj->parent_link_name);
      j.child_link = static_cast<int>(k) + 1;
      j.origin = to_frame(uj->parent_to_joint_origin_transform);
      check_origin(j.origin, src_, XmlIndex::line_or(index_.joint_origin_line, name, joint_line(name)),
                   owner + ": <origin>");
      if (j.type != JointType::Fixed) {
        const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
        if (!(axis.norm() > 1e-12)) src_.fail(joint_line(name), owner + ": <axis> must not be zero");
        j.axis = axis.normalized();
      }
      if (uj->limits) {
        j.lower = uj->limits->lower;
        j.upper = uj->limits->upper;
        j.effort = uj->limits->effort;
        j.velocity = uj->limits->velocity;
      }
      if ((j.type == JointType::Revolute || j.type == JointType::Prismatic) && !(j.lower <= j.upper))
        src_.fail(joint_line(name), owner + ": <limit> lower is above upper");
      if (uj->mimic) {
        j.mimic_multiplier = uj->mimic->multiplier;
        j.mimic_offset = uj->mimic->offset;
        mimic_names_[k] = uj->mimic->joint_name;
      }
      model_.links[k + 1].parent_joint = static_cast<int>(k);
      model_.joints.push_back(j);
    }
    for (const auto& [k, target] : mimic_names_) {
      const int m = model_.joint_index(target);
      const std::string& name = model_.joints[k].name;
      if (m < 0 || m == static_cast<int>(k))
        src_.fail(joint_line(name), "joint " + in_quotes(name) + ": <mimic> names unknown joint " + in_quotes(target));
      model_.joints[k].mimic_joint = m;
    }
  }

  Source src_;
  XmlIndex index_;
  RoverModel model_;
  fs::path urdf_dir_;
  std::map<std::string, int> mesh_cache_;
  std::map<std::size_t, std::string> mimic_names_;
};

}  // namespace

RoverModel load_rover_model(const std::string& urdf_path) {
  return Loader(urdf_path).load();
}

}  // namespace mobmanip::sim
