// URDF + meshes -> RoverModel. urdfdom parses the robot; a light tinyxml2 pass over the same text gives
// line numbers, checks the joint tree and every number before urdfdom sees them; assimp reads meshes.
#include "mobmanip/sim/model_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/link_tree.hpp"

namespace mobmanip::sim {
namespace {

namespace fs = std::filesystem;

// ---- errors -------------------------------------------------------------------------------------------

/// Where errors point: the file as the caller named it.
struct Source {
  std::string file;

  [[noreturn]] void fail(int line, std::string message) const {
    std::replace(message.begin(), message.end(), '\n', ' ');  // one line, whatever a library said
    std::replace(message.begin(), message.end(), '\r', ' ');
    throw InputError(line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message);
  }
};

std::string in_quotes(const std::string& s) {
  return "'" + s + "'";
}

std::string format_vector(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

// ---- the light XML pass ---------------------------------------------------------------------------------

/// Lines of one <visual> or <collision>: of its shape (<box>, <mesh>, ...) and of its <origin>.
struct GeometryLines {
  int shape = 0;
  int origin = 0;
};

/// What the tinyxml2 pass learns: line numbers, and the joint tree in document order.
struct XmlIndex {
  std::map<std::string, int> link_line;
  std::map<std::string, int> mass_line;             ///< link name -> line of its <inertial><mass>
  std::map<std::string, int> inertia_line;          ///< link name -> line of its <inertial><inertia>
  std::map<std::string, int> inertial_origin_line;  ///< link name -> line of its <inertial><origin>
  std::map<std::string, int> joint_line;
  std::map<std::string, int> joint_origin_line;  ///< joint name -> line of its <origin>
  /// link name -> its <visual>s and <collision>s, in document order (urdfdom keeps that order)
  std::map<std::string, std::vector<GeometryLines>> visual_lines, collision_lines;
  std::vector<std::string> links_topological;   ///< root first, then breadth first
  std::vector<std::string> joints_topological;  ///< joints_topological[k] is the parent of links[k + 1]
};

/// Attributes that hold one or more numbers in URDF.
bool is_numeric_attribute(const std::string& element, const std::string& attribute) {
  static const std::set<std::string> kNumeric = {"xyz",
                                                 "rpy",
                                                 "size",
                                                 "radius",
                                                 "length",
                                                 "scale",
                                                 "lower",
                                                 "upper",
                                                 "effort",
                                                 "velocity",
                                                 "multiplier",
                                                 "offset",
                                                 "damping",
                                                 "friction",
                                                 "rgba",
                                                 "ixx",
                                                 "ixy",
                                                 "ixz",
                                                 "iyy",
                                                 "iyz",
                                                 "izz",
                                                 "soft_lower_limit",
                                                 "soft_upper_limit",
                                                 "k_position",
                                                 "k_velocity",
                                                 "rising",
                                                 "falling",
                                                 "reference_position"};
  if (element == "mass" && attribute == "value") return true;
  return kNumeric.count(attribute) > 0;
}

/// True when `text` is a whitespace-separated list of finite numbers (at least one).
bool is_finite_number_list(const char* text) {
  const char* p = text;
  int count = 0;
  while (true) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (*p == '\0') break;
    char* end = nullptr;
    const double value = std::strtod(p, &end);
    if (end == p || !std::isfinite(value)) return false;
    if (*end != '\0' && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r') return false;
    ++count;
    p = end;
  }
  return count > 0;
}

/// Checks every numeric attribute below `element`; `owner` names the enclosing link or joint.
void check_numbers(const Source& src, const tinyxml2::XMLElement* element, const std::string& owner) {
  for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (is_numeric_attribute(element->Name(), a->Name()) && !is_finite_number_list(a->Value())) {
      src.fail(element->GetLineNum(), owner + ": <" + element->Name() + "> attribute " + a->Name() + "=\"" +
                                          a->Value() + "\" is not a list of finite numbers");
    }
  }
  for (const tinyxml2::XMLElement* c = element->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
    check_numbers(src, c, owner);
}

/// The line of `e`'s first child `name`, else of `e`.
int line_of_child(const tinyxml2::XMLElement* e, const char* name) {
  const tinyxml2::XMLElement* c = e->FirstChildElement(name);
  return (c ? c : e)->GetLineNum();
}

const char* required_attribute(const Source& src, const tinyxml2::XMLElement* e, const char* name,
                               const std::string& owner) {
  const char* v = e->Attribute(name);
  if (v == nullptr || *v == '\0')
    src.fail(e->GetLineNum(), owner + "<" + e->Name() + "> has no " + name + " attribute");
  return v;
}

XmlIndex scan_xml(const Source& src, const std::string& text) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    // ErrorStr() is "Error=NAME ErrorID=N (0xN) Line number=L: detail"; keep the name and the detail,
    // and say "XMLElement name=link" as "element <link>"
    const std::string all = doc.ErrorStr();
    const std::size_t colon = all.find(": ");
    std::string detail = colon == std::string::npos ? "" : all.substr(colon + 2);
    const std::string element_prefix = "XMLElement name=";
    if (detail.compare(0, element_prefix.size(), element_prefix) == 0)
      detail = "element <" + detail.substr(element_prefix.size()) + ">";
    src.fail(doc.ErrorLineNum(),
             std::string("malformed XML (") + doc.ErrorName() + ")" + (detail.empty() ? "" : ": " + detail));
  }
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot")
    src.fail(robot ? robot->GetLineNum() : 0, "the root element must be <robot>");

  XmlIndex index;
  std::vector<std::string> link_order;
  for (const auto* e = robot->FirstChildElement("link"); e != nullptr; e = e->NextSiblingElement("link")) {
    const std::string name = required_attribute(src, e, "name", "");
    if (index.link_line.count(name)) src.fail(e->GetLineNum(), "link " + in_quotes(name) + " is defined twice");
    index.link_line[name] = e->GetLineNum();
    link_order.push_back(name);
    check_numbers(src, e, "link " + in_quotes(name));
    if (const auto* inertial = e->FirstChildElement("inertial")) {
      const auto* mass = inertial->FirstChildElement("mass");
      const auto* inertia = inertial->FirstChildElement("inertia");
      index.mass_line[name] = (mass ? mass : inertial)->GetLineNum();
      index.inertia_line[name] = (inertia ? inertia : inertial)->GetLineNum();
      index.inertial_origin_line[name] = line_of_child(inertial, "origin");
    }
    for (const char* kind : {"visual", "collision"}) {
      auto& lines = (kind[0] == 'v' ? index.visual_lines : index.collision_lines)[name];
      for (const auto* v = e->FirstChildElement(kind); v != nullptr; v = v->NextSiblingElement(kind)) {
        const auto* g = v->FirstChildElement("geometry");
        const auto* shape = g ? g->FirstChildElement() : nullptr;  // urdfdom reads the first child as the shape
        lines.push_back({(shape ? shape : g ? g : v)->GetLineNum(), line_of_child(v, "origin")});
      }
    }
  }
  if (link_order.empty()) src.fail(robot->GetLineNum(), "<robot> has no links");

  // the joint tree: every joint names known links, every link has at most one parent
  std::map<std::string, std::string> parent_joint_of;                                // child link -> joint
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> children;  // link -> (joint, child)
  for (const auto* e = robot->FirstChildElement("joint"); e != nullptr; e = e->NextSiblingElement("joint")) {
    const std::string name = required_attribute(src, e, "name", "");
    const std::string owner = "joint " + in_quotes(name);
    if (index.joint_line.count(name)) src.fail(e->GetLineNum(), owner + " is defined twice");
    index.joint_line[name] = e->GetLineNum();
    index.joint_origin_line[name] = line_of_child(e, "origin");
    check_numbers(src, e, owner);
    const auto* p = e->FirstChildElement("parent");
    const auto* c = e->FirstChildElement("child");
    if (p == nullptr || c == nullptr) src.fail(e->GetLineNum(), owner + " needs a <parent> and a <child>");
    const std::string parent = required_attribute(src, p, "link", owner + ": ");
    const std::string child = required_attribute(src, c, "link", owner + ": ");
    if (!index.link_line.count(parent)) src.fail(p->GetLineNum(), owner + ": unknown parent link " + in_quotes(parent));
    if (!index.link_line.count(child)) src.fail(c->GetLineNum(), owner + ": unknown child link " + in_quotes(child));
    if (parent == child)
      src.fail(e->GetLineNum(), owner + ": link " + in_quotes(child) + " is its own parent (a cycle)");
    const auto previous = parent_joint_of.find(child);
    if (previous != parent_joint_of.end())
      src.fail(e->GetLineNum(), owner + ": link " + in_quotes(child) + " has two parent joints, " +
                                    in_quotes(previous->second) + " and " + in_quotes(name));
    parent_joint_of[child] = name;
    children[parent].emplace_back(name, child);
  }

  std::vector<std::string> roots;
  for (const auto& l : link_order)
    if (!parent_joint_of.count(l)) roots.push_back(l);
  if (roots.empty()) src.fail(robot->GetLineNum(), "the joint tree has no root link (the joints form a cycle)");
  if (roots.size() > 1)
    src.fail(index.link_line[roots[1]], "link " + in_quotes(roots[1]) +
                                            " has no parent joint: the tree has two roots, " + in_quotes(roots[0]) +
                                            " and " + in_quotes(roots[1]));
  if (roots[0] != "base_link")
    src.fail(index.link_line[roots[0]], "the root link is " + in_quotes(roots[0]) + "; it must be 'base_link'");

  index.links_topological.push_back(roots[0]);
  for (std::size_t k = 0; k < index.links_topological.size(); ++k) {
    const auto it = children.find(index.links_topological[k]);
    if (it == children.end()) continue;
    for (const auto& [joint, child] : it->second) {
      index.links_topological.push_back(child);
      index.joints_topological.push_back(joint);
    }
  }
  if (index.links_topological.size() != link_order.size()) {
    // one root, at most one parent each: whatever was not reached hangs on a cycle
    const std::set<std::string> reached(index.links_topological.begin(), index.links_topological.end());
    for (const auto& l : link_order) {
      if (!reached.count(l)) {
        const std::string& j = parent_joint_of[l];
        src.fail(index.joint_line[j], "joint " + in_quotes(j) + ": link " + in_quotes(l) +
                                          " is on a cycle of joints, not connected to 'base_link'");
      }
    }
  }
  return index;
}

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

// ---- meshes ---------------------------------------------------------------------------------------------

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

/// The file a URDF mesh filename names, per load_rover_model()'s rules.
fs::path resolve_mesh_path(const std::string& filename, const fs::path& urdf_dir, const Source& src, int line,
                           const std::string& owner) {
  const std::string package_prefix = "package://mobmanip/";
  if (starts_with(filename, package_prefix))
    return (urdf_dir.parent_path() / filename.substr(package_prefix.size())).lexically_normal();
  if (starts_with(filename, "package://"))
    src.fail(line, owner + ": mesh " + in_quotes(filename) + ": only package://mobmanip/ is known (no ROS here)");
  const std::string path = starts_with(filename, "file://") ? filename.substr(7) : filename;
  if (path.empty()) src.fail(line, owner + ": <mesh> has an empty filename");
  const fs::path p(path);
  return (p.is_absolute() ? p : urdf_dir / p).lexically_normal();
}

/// What append_node() saw that the loader rejects.
struct MeshFaults {
  double reach = 0.0;      ///< m, the largest |x|, |y| or |z| of a scaled vertex (infinite for a non-finite one)
  bool bad_index = false;  ///< a face names a vertex its mesh does not have
};

void append_node(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale,
                 Mesh& out, MeshFaults& faults) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  Eigen::Matrix3d linear;
  Eigen::Vector3d offset;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) linear(r, c) = scale[r] * transform[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
    offset[r] = scale[r] * transform[static_cast<unsigned>(r)][3];
  }
  const Eigen::Matrix3d normal_map = linear.inverse().transpose();
  const bool mirrored = linear.determinant() < 0.0;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Eigen::Vector3d q = linear * Eigen::Vector3d(p.x, p.y, p.z) + offset;
      const double reach = q.allFinite() ? q.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
      faults.reach = std::max(faults.reach, reach);
      // beyond the limit the mesh is rejected; no float conversion of a value a float cannot hold
      out.vertices.push_back(reach <= kMaxModelSize ? Eigen::Vector3f(q.cast<float>()) : Eigen::Vector3f::Zero());
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      if (mesh->HasNormals())
        n = normal_map * Eigen::Vector3d(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z);
      const double length = n.norm();
      out.normals.push_back(length > 1e-12 && std::isfinite(length) ? Eigen::Vector3f((n / length).cast<float>())
                                                                    : Eigen::Vector3f::Zero());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not surfaces
      if (face.mIndices[0] >= mesh->mNumVertices || face.mIndices[1] >= mesh->mNumVertices ||
          face.mIndices[2] >= mesh->mNumVertices) {
        faults.bad_index = true;
        continue;
      }
      out.indices.push_back(base + face.mIndices[0]);
      out.indices.push_back(base + face.mIndices[mirrored ? 2 : 1]);
      out.indices.push_back(base + face.mIndices[mirrored ? 1 : 2]);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    append_node(scene, node->mChildren[c], transform, scale, out, faults);
}

Mesh load_mesh(const fs::path& path, const Eigen::Vector3d& scale, const Source& src, int line,
               const std::string& owner) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) src.fail(line, owner + ": mesh file " + in_quotes(path.string()) + " not found");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                                              aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    src.fail(line, owner + ": cannot read mesh " + in_quotes(path.string()) + ": " + importer.GetErrorString());
  Mesh mesh;
  mesh.path = path.string();
  MeshFaults faults;
  append_node(scene, scene->mRootNode, aiMatrix4x4(), scale, mesh, faults);
  if (faults.bad_index)
    src.fail(line, owner + ": mesh " + in_quotes(path.string()) + " has a face with a vertex index out of range");
  if (!(faults.reach <= kMaxModelSize)) {
    std::ostringstream what;
    what << owner << ": mesh " << in_quotes(path.string()) << " scaled by " << format_vector(scale) << " reaches "
         << faults.reach << " m from the link frame; the limit is " << kMaxModelSize << " m";
    src.fail(line, what.str());
  }
  if (mesh.indices.empty()) src.fail(line, owner + ": mesh " + in_quotes(path.string()) + " has no triangles");
  for (std::uint32_t i : mesh.indices) {
    if (mesh.normals[i].squaredNorm() == 0.0f)
      src.fail(line, owner + ": mesh " + in_quotes(path.string()) + " has a degenerate triangle (no normal)");
  }
  return mesh;
}

// ---- checks ---------------------------------------------------------------------------------------------

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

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
  if (!(in.mass > 0.0)) {
    std::ostringstream value;
    value << in.mass;
    src.fail(mass_line, owner + ": mass must be positive, is " + value.str() + " kg");
  }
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

/// Table 1 row from a fixed transform Rz(theta) Tz(d) Tx(a) Rx(alpha); false when F is not of that form.
bool dh_row_from_transform(const Frame& f, DhJoint& row) {
  constexpr double kTolerance = 1e-9;
  const Eigen::Matrix3d& r = f.rotation;
  if (std::fabs(r(2, 0)) > kTolerance) return false;  // x_i must be perpendicular to z_{i-1}
  const double theta = std::atan2(r(1, 0), r(0, 0));
  const double alpha = std::atan2(r(2, 1), r(2, 2));
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  if (!(r - expected).isZero(kTolerance)) return false;
  const Eigen::Vector3d& p = f.translation;
  const double ct = std::cos(theta), st = std::sin(theta);
  if (std::fabs(-p.x() * st + p.y() * ct) > kTolerance) return false;  // no offset along y_{i-1} rotated
  row.theta = theta;
  row.d = p.z();
  row.a = p.x() * ct + p.y() * st;
  row.alpha = alpha;
  return true;
}

const char* type_name(JointType t) {
  switch (t) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
  }
  return "?";
}

// ---- the loader ---------------------------------------------------------------------------------------

class Loader {
 public:
  explicit Loader(const std::string& path) : src_{path} {}

  RoverModel load() {
    const std::string text = read_text();
    index_ = scan_xml(src_, text);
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
    zero_pose_ = std::move(zero.pose);
    find_parts();
    derive_arm();
    derive_geometry();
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

  int link_line(const std::string& name) const {
    const auto it = index_.link_line.find(name);
    return it == index_.link_line.end() ? 0 : it->second;
  }
  int joint_line(const std::string& name) const {
    const auto it = index_.joint_line.find(name);
    return it == index_.joint_line.end() ? 0 : it->second;
  }
  static int line_or(const std::map<std::string, int>& lines, const std::string& name, int fallback) {
    const auto it = lines.find(name);
    return it == lines.end() ? fallback : it->second;
  }
  int joint_line(int j) const { return joint_line(model_.joints[static_cast<std::size_t>(j)].name); }
  Joint& joint(int j) { return model_.joints[static_cast<std::size_t>(j)]; }
  const Link& link(int l) const { return model_.links[static_cast<std::size_t>(l)]; }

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

  /// The lines of a link's k-th <visual> or <collision> (`lines`: index_.visual_lines or collision_lines).
  GeometryLines geometry_lines(const std::map<std::string, std::vector<GeometryLines>>& lines,
                               const std::string& link_name, std::size_t k) const {
    const auto it = lines.find(link_name);
    if (it != lines.end() && k < it->second.size()) return it->second[k];
    return {link_line(link_name), link_line(link_name)};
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
      check_origin(inertial_frame, src_, line_or(index_.inertial_origin_line, name, link_line(name)),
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
            read_geometry(*v->geometry, v->origin, name, "visual", geometry_lines(index_.visual_lines, name, k));
        if (v->material)
          g.rgba =
              Eigen::Vector4f(v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a);
        l.visuals.push_back(g);
      }
      for (std::size_t k = 0; k < ul->collision_array.size(); ++k) {
        const auto& c = ul->collision_array[k];
        if (!c || !c->geometry) continue;
        const GeometryLines lines = geometry_lines(index_.collision_lines, name, k);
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
      check_origin(j.origin, src_, line_or(index_.joint_origin_line, name, joint_line(name)), owner + ": <origin>");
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

  /// The joint's axis in the body frame at the zero configuration.
  Eigen::Vector3d body_axis(int j) const {
    const Joint& jt = model_.joints[static_cast<std::size_t>(j)];
    return zero_pose_[static_cast<std::size_t>(jt.child_link)].rotation * jt.axis;
  }

  int require_joint(const std::string& name, JointType type, const char* role) {
    const int j = model_.joint_index(name);
    if (j < 0)
      src_.fail(0, "missing joint " + in_quotes(name) + " (the " + role + "; it must be " + type_name(type) + ")");
    if (joint(j).type != type)
      src_.fail(joint_line(name), "joint " + in_quotes(name) + " (the " + role + ") must be " + type_name(type) +
                                      ", is " + type_name(joint(j).type));
    return j;
  }

  void require_body_axis(int j, const Eigen::Vector3d& expected, const char* what) {
    if (!(body_axis(j) - expected).isZero(1e-9))
      src_.fail(joint_line(j), "joint " + in_quotes(joint(j).name) + ": axis must be " + what +
                                   " of base_link at the zero configuration, is " + format_vector(body_axis(j)));
  }

  void find_parts() {
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
    for (int i = 0; i < kWheelCount; ++i) {
      const std::string n = std::to_string(i + 1);
      const auto w = static_cast<std::size_t>(i);
      model_.wheel_joints[w] = require_joint("wheel_" + n + "_joint", JointType::Continuous, "wheel drive");
      require_body_axis(model_.wheel_joints[w], y, "+y (a positive rate drives forward)");
      model_.steer_joints[w] = -1;
      if (model_.geometry.steerable[w]) {
        model_.steer_joints[w] = require_joint("steer_" + n + "_joint", JointType::Revolute, "steering joint");
        require_body_axis(model_.steer_joints[w], z, "+z (vertical)");
      }
    }
    const char* sides[2] = {"left", "right"};
    for (int s = 0; s < 2; ++s) {
      const std::string side = sides[s];
      const auto k = static_cast<std::size_t>(s);
      model_.rocker_joints[k] = require_joint("rocker_" + side + "_joint", JointType::Revolute, "rocker pivot");
      model_.bogie_joints[k] = require_joint("bogie_" + side + "_joint", JointType::Revolute, "bogie pivot");
      require_body_axis(model_.rocker_joints[k], y, "+y");
      require_body_axis(model_.bogie_joints[k], y, "+y");
    }
    const Joint& right = joint(model_.rocker_joints[kRight]);
    if (right.mimic_joint != model_.rocker_joints[kLeft] || right.mimic_multiplier != -1.0 || right.mimic_offset != 0.0)
      src_.fail(joint_line(right.name),
                "joint 'rocker_right_joint' must carry <mimic joint=\"rocker_left_joint\" "
                "multiplier=\"-1\"/> (the differential)");
    for (int i = 0; i < 5; ++i)
      model_.arm_joints[static_cast<std::size_t>(i)] =
          require_joint("arm_joint_" + std::to_string(i + 1), JointType::Revolute, "arm joint");
    model_.tool_link = model_.link_index("tool");
    if (model_.tool_link < 0) src_.fail(0, "missing link 'tool' (the arm's tool frame, child of 'tool_joint')");
    if (model_.link_index("arm_base") < 0) src_.fail(0, "missing link 'arm_base' (the arm's DH frame 0)");
  }

  void derive_arm() {
    const int arm_base = model_.link_index("arm_base");
    std::array<DhJoint, 5> rows{};
    int parent = arm_base;
    for (int i = 0; i < 5; ++i) {
      const int j = model_.arm_joints[static_cast<std::size_t>(i)];
      const Joint& jt = joint(j);
      if (jt.parent_link != parent)
        src_.fail(joint_line(j), "joint " + in_quotes(jt.name) + ": parent link must be " +
                                     in_quotes(link(parent).name) +
                                     " (the arm is one serial chain from 'arm_base' to 'tool')");
      if (!(jt.axis - Eigen::Vector3d::UnitZ()).isZero(1e-9))
        src_.fail(joint_line(j), "joint " + in_quotes(jt.name) +
                                     ": the arm is not in DH form: the axis must be +z (0 0 1) of the joint frame");
      parent = jt.child_link;
    }
    const Link& tool = link(model_.tool_link);
    const Joint* tool_joint =
        tool.parent_joint >= 0 ? &model_.joints[static_cast<std::size_t>(tool.parent_joint)] : nullptr;
    if (tool_joint == nullptr || tool_joint->type != JointType::Fixed || tool_joint->parent_link != parent)
      src_.fail(link_line("tool"), "link 'tool' must hang on a fixed joint from " + in_quotes(link(parent).name));
    for (int i = 0; i < 5; ++i) {
      const Joint& jt = joint(model_.arm_joints[static_cast<std::size_t>(i)]);
      const Joint& next = i < 4 ? joint(model_.arm_joints[static_cast<std::size_t>(i) + 1]) : *tool_joint;
      DhJoint& row = rows[static_cast<std::size_t>(i)];
      if (!dh_row_from_transform(next.origin, row))
        src_.fail(joint_line(next.name), "joint " + in_quotes(next.name) +
                                             ": the arm is not in DH form: the origin must be "
                                             "Rz(theta) Tz(d) Tx(a) Rx(alpha) (row " +
                                             std::to_string(i + 1) + " of Table 1)");
      row.type = mobmanip::JointType::Revolute;
      row.lower = jt.lower;
      row.upper = jt.upper;
      row.max_velocity = jt.velocity;
    }
    model_.arm = DhChain<5>(rows);
    const Joint& first = joint(model_.arm_joints[0]);
    model_.arm_base = zero_pose_[static_cast<std::size_t>(arm_base)] * first.origin;
  }

  void derive_geometry() {
    std::array<Eigen::Vector3d, kWheelCount> centre;
    RockerBogieGeometry& g = model_.geometry;
    for (int i = 0; i < kWheelCount; ++i) {
      const auto w = static_cast<std::size_t>(i);
      const Joint& jt = joint(model_.wheel_joints[w]);
      const Link& wheel = link(jt.child_link);
      centre[w] = zero_pose_[static_cast<std::size_t>(jt.child_link)].translation;
      const Geometry* cylinder = nullptr;
      for (const Geometry& c : wheel.collisions)
        if (c.type == GeometryType::Cylinder && cylinder == nullptr) cylinder = &c;
      if (cylinder == nullptr)
        src_.fail(link_line(wheel.name),
                  "link " + in_quotes(wheel.name) + ": a wheel needs a <collision> <cylinder> (its radius)");
      if (std::fabs(std::fabs(cylinder->origin.rotation.col(2).dot(jt.axis)) - 1.0) > 1e-9 ||
          !cylinder->origin.translation.isZero(1e-9))
        src_.fail(link_line(wheel.name),
                  "link " + in_quotes(wheel.name) +
                      ": the collision cylinder must be centred on the wheel joint, along its axis");
      g.wheel_radius[w] = cylinder->radius;
    }
    constexpr double kTolerance = 1e-6;
    const auto fail_layout = [&](int wheel, const std::string& what) {
      src_.fail(joint_line(model_.wheel_joints[static_cast<std::size_t>(wheel)]),
                "joint " + in_quotes(joint(model_.wheel_joints[static_cast<std::size_t>(wheel)]).name) +
                    ": wheel layout is not Table 2's: " + what);
    };
    if (std::fabs(centre[1].x()) > kTolerance || std::fabs(centre[4].x()) > kTolerance)
      fail_layout(std::fabs(centre[1].x()) > kTolerance ? 1 : 4, "the middle wheels must be at x = 0 of base_link");
    if (std::fabs(centre[0].x() - centre[5].x()) > kTolerance) fail_layout(5, "front wheels at different x");
    if (std::fabs(centre[2].x() - centre[3].x()) > kTolerance) fail_layout(3, "rear wheels at different x");
    g.a = 0.5 * (centre[0].x() + centre[5].x());
    g.c = -0.5 * (centre[2].x() + centre[3].x());
    if (!(g.a > 0.0)) fail_layout(0, "the front wheels must be ahead of the middle wheels");
    if (!(g.c > 0.0)) fail_layout(2, "the rear wheels must be behind the middle wheels");
    const double tracks[3] = {centre[0].y() - centre[5].y(), centre[1].y() - centre[4].y(),
                              centre[2].y() - centre[3].y()};
    g.b = (tracks[0] + tracks[1] + tracks[2]) / 3.0;
    for (int p = 0; p < 3; ++p) {
      if (std::fabs(tracks[p] - g.b) > kTolerance) fail_layout(p, "the three axles must have the same track");
    }
    for (int i = 0; i < 3; ++i) {
      if (!(centre[static_cast<std::size_t>(i)].y() > 0.0) ||
          std::fabs(centre[static_cast<std::size_t>(i)].y() + centre[static_cast<std::size_t>(5 - i)].y()) > kTolerance)
        fail_layout(i, "wheels 1-3 must be on the left (+y), mirrored by 6-4 on the right");
    }
    g.steer_min = -std::numeric_limits<double>::infinity();
    g.steer_max = std::numeric_limits<double>::infinity();
    for (int s : model_.steer_joints) {
      if (s < 0) continue;
      g.steer_min = std::max(g.steer_min, joint(s).lower);
      g.steer_max = std::min(g.steer_max, joint(s).upper);
    }
  }

  Source src_;
  XmlIndex index_;
  RoverModel model_;
  fs::path urdf_dir_;
  std::vector<Frame> zero_pose_;
  std::map<std::string, int> mesh_cache_;
  std::map<std::size_t, std::string> mimic_names_;
};

}  // namespace

RoverModel load_rover_model(const std::string& urdf_path) {
  return Loader(urdf_path).load();
}

}  // namespace mobmanip::sim
