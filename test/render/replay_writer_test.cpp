// The replay .glb read back by hand (glTF 2.0 specification): the container, the JSON, the accessors over
// the BIN chunk, the nodes, the meshes, the animation against the poses fed in.

#include "mobmanip/render/replay_writer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "test_scenes.hpp"

namespace mr = mobmanip::render;
namespace ms = mobmanip::sim;

namespace {

// ---- a small JSON reader: enough for glTF's JSON chunk ----

struct Json {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind = Kind::kNull;
  double number = 0.0;
  std::string text;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;

  bool has(const std::string& key) const {
    for (const auto& m : members)
      if (m.first == key) return true;
    return false;
  }
  const Json& operator[](const std::string& key) const {
    for (const auto& m : members)
      if (m.first == key) return m.second;
    throw std::out_of_range("no member " + key);
  }
  const Json& operator[](std::size_t i) const { return items.at(i); }
  std::size_t size() const { return kind == Kind::kObject ? members.size() : items.size(); }
  int integer() const { return static_cast<int>(number); }
};

class JsonParser {
 public:
  explicit JsonParser(const std::string& text) : s_(text) {}
  Json parse() {
    Json v = value();
    space();
    if (i_ != s_.size()) throw std::runtime_error("JSON: trailing text at " + std::to_string(i_));
    return v;
  }

 private:
  void space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
  }
  void expect(char c) {
    space();
    if (i_ >= s_.size() || s_[i_] != c) throw std::runtime_error(std::string("JSON: expected ") + c);
    ++i_;
  }
  bool next_is(char c) {
    space();
    return i_ < s_.size() && s_[i_] == c;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (s_.at(i_) != '"') {
      char c = s_[i_++];
      if (c == '\\') {
        c = s_.at(i_++);
        if (c == 'u') {
          out += static_cast<char>(std::strtol(s_.substr(i_, 4).c_str(), nullptr, 16));
          i_ += 4;
          continue;
        }
        c = c == 'n' ? '\n' : c == 't' ? '\t' : c;
      }
      out += c;
    }
    ++i_;
    return out;
  }
  Json value() {
    Json v;
    space();
    const char c = s_.at(i_);
    if (c == '{') {
      v.kind = Json::Kind::kObject;
      ++i_;
      while (!next_is('}')) {
        if (!v.members.empty()) expect(',');
        std::string key = string();
        expect(':');
        v.members.emplace_back(std::move(key), value());
      }
      ++i_;
    } else if (c == '[') {
      v.kind = Json::Kind::kArray;
      ++i_;
      while (!next_is(']')) {
        if (!v.items.empty()) expect(',');
        v.items.push_back(value());
      }
      ++i_;
    } else if (c == '"') {
      v.kind = Json::Kind::kString;
      v.text = string();
    } else if (s_.compare(i_, 4, "true") == 0 || s_.compare(i_, 5, "false") == 0 || s_.compare(i_, 4, "null") == 0) {
      v.kind = c == 'n' ? Json::Kind::kNull : Json::Kind::kBool;
      v.number = c == 't' ? 1.0 : 0.0;
      i_ += c == 'f' ? 5 : 4;
    } else {
      char* end = nullptr;
      v.kind = Json::Kind::kNumber;
      v.number = std::strtod(s_.c_str() + i_, &end);
      if (end == s_.c_str() + i_) throw std::runtime_error("JSON: bad value at " + std::to_string(i_));
      i_ = static_cast<std::size_t>(end - s_.c_str());
    }
    return v;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

// ---- the .glb container ----

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b.at(at + static_cast<std::size_t>(k)));
  return v;
}

struct Glb {
  Json json;
  std::string bin;
  float f(int accessor, std::size_t element, int component) const;
  std::uint32_t index(int accessor, std::size_t element) const;
  std::size_t at(int accessor, std::size_t element, int component, int components) const;
};

std::size_t Glb::at(int accessor, std::size_t element, int component, int components) const {
  const Json& a = json["accessors"][static_cast<std::size_t>(accessor)];
  const Json& view = json["bufferViews"][static_cast<std::size_t>(a["bufferView"].integer())];
  const std::size_t offset = static_cast<std::size_t>(view.has("byteOffset") ? view["byteOffset"].integer() : 0) +
                             static_cast<std::size_t>(a.has("byteOffset") ? a["byteOffset"].integer() : 0);
  return offset + 4 * (element * static_cast<std::size_t>(components) + static_cast<std::size_t>(component));
}

int components_of(const Json& accessor) {
  const std::string& t = accessor["type"].text;
  return t == "SCALAR" ? 1 : t == "VEC2" ? 2 : t == "VEC3" ? 3 : t == "VEC4" ? 4 : 16;
}

float Glb::f(int accessor, std::size_t element, int component) const {
  const Json& a = json["accessors"][static_cast<std::size_t>(accessor)];
  EXPECT_EQ(a["componentType"].integer(), 5126);  // FLOAT
  const std::uint32_t bits = u32(bin, at(accessor, element, component, components_of(a)));
  float v;
  std::memcpy(&v, &bits, 4);
  return v;
}

std::uint32_t Glb::index(int accessor, std::size_t element) const {
  EXPECT_EQ(json["accessors"][static_cast<std::size_t>(accessor)]["componentType"].integer(), 5125);  // UNSIGNED_INT
  return u32(bin, at(accessor, element, 0, 1));
}

// Reads a .glb, checking the container as it goes (header, chunk order, lengths, padding).
Glb read_glb(const std::string& b) {
  Glb g;
  EXPECT_GE(b.size(), 20u);
  EXPECT_EQ(b.substr(0, 4), "glTF");
  EXPECT_EQ(u32(b, 4), 2u);
  EXPECT_EQ(u32(b, 8), b.size());
  const std::uint32_t json_length = u32(b, 12);
  EXPECT_EQ(b.substr(16, 4), "JSON");
  EXPECT_EQ(json_length % 4, 0u);
  const std::string json = b.substr(20, json_length);
  const std::size_t last = json.find_last_not_of(' ');
  EXPECT_GE(last + 4, json.size()) << "more than 3 padding spaces";
  g.json = JsonParser(json).parse();
  const std::size_t bin_at = 20 + json_length;
  if (bin_at < b.size()) {
    const std::uint32_t bin_length = u32(b, bin_at);
    EXPECT_EQ(b.substr(bin_at + 4, 4), std::string("BIN\0", 4));
    EXPECT_EQ(bin_length % 4, 0u);
    EXPECT_EQ(bin_at + 8 + bin_length, b.size());
    g.bin = b.substr(bin_at + 8, bin_length);
    const auto buffer_length = static_cast<std::size_t>(g.json["buffers"][0]["byteLength"].integer());
    EXPECT_LE(buffer_length, g.bin.size());
    EXPECT_GT(buffer_length + 4, g.bin.size());
    for (std::size_t k = buffer_length; k < g.bin.size(); ++k) EXPECT_EQ(g.bin[k], '\0');
  }
  return g;
}

// ---- the scene and the run fed to the writer ----

// box_scene(true) (a box on "chassis", a static rock, a 33 x 33 heightfield) with a second body "arm" drawn
// with the box mesh in another colour, offset and turned in the body frame
ms::SceneDescription two_body_scene() {
  ms::SceneDescription scene = mr::testing::box_scene(true);
  scene.body_names.push_back("arm \"A\"");
  ms::SceneObject arm;
  arm.mesh = 0;
  arm.body = 1;
  arm.rgba = Eigen::Vector4f(0.9f, 0.2f, 0.1f, 1.0f);
  arm.local.translation = Eigen::Vector3d(0.1, 0.0, 0.3);
  arm.local.rotation = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.objects.push_back(arm);
  return scene;
}

ms::ScenePoses two_body_poses(double t) {
  ms::ScenePoses p = mr::testing::box_poses(t);
  p.bodies[0].rotation = Eigen::AngleAxisd(0.7 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  mobmanip::Frame arm;
  arm.translation = Eigen::Vector3d(0.3 * t, -0.2, 0.8 + 0.1 * t);
  arm.rotation = Eigen::AngleAxisd(2.0 * t, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  p.bodies.push_back(arm);
  return p;
}

constexpr double kDt = 1.0 / 30.0;
constexpr int kFrames = 61;

// the file of a run of `frames` frames at 30 fps, written through end()
std::string replay(const ms::SceneDescription& scene, int frames = kFrames) {
  std::string file;
  int writes = 0;
  mr::ReplayWriter w([&](const std::string& glb) {
    file = glb;
    ++writes;
  });
  w.begin(scene);
  for (int k = 0; k < frames; ++k) w.frame(two_body_poses(k * kDt));
  EXPECT_EQ(w.end(), frames);
  EXPECT_EQ(w.end(), frames);  // a second end() writes nothing more
  EXPECT_EQ(writes, 1);
  return file;
}

int node_named(const Json& json, const std::string& name) {
  for (std::size_t i = 0; i < json["nodes"].size(); ++i)
    if (json["nodes"][i]["name"].text == name) return static_cast<int>(i);
  ADD_FAILURE() << "no node " << name;
  return -1;
}

// the sampler animating `path` of node `node`
const Json& sampler_of(const Json& json, int node, const std::string& path) {
  const Json& anim = json["animations"][0];
  for (const Json& c : anim["channels"].items)
    if (c["target"]["node"].integer() == node && c["target"]["path"].text == path)
      return anim["samplers"][static_cast<std::size_t>(c["sampler"].integer())];
  throw std::out_of_range("no channel");
}

TEST(ReplayWriter, ContainerAndAccessorsFitTheBinChunk) {
  const Glb g = read_glb(replay(two_body_scene()));
  EXPECT_EQ(g.json["asset"]["version"].text, "2.0");
  const std::size_t bin_length = static_cast<std::size_t>(g.json["buffers"][0]["byteLength"].integer());
  for (const Json& v : g.json["bufferViews"].items) {
    EXPECT_EQ(v["buffer"].integer(), 0);
    EXPECT_LE(static_cast<std::size_t>(v["byteOffset"].integer() + v["byteLength"].integer()), bin_length);
  }
  for (std::size_t i = 0; i < g.json["accessors"].size(); ++i) {
    const Json& a = g.json["accessors"][i];
    const Json& v = g.json["bufferViews"][static_cast<std::size_t>(a["bufferView"].integer())];
    const std::size_t offset = a.has("byteOffset") ? static_cast<std::size_t>(a["byteOffset"].integer()) : 0;
    EXPECT_EQ(offset % 4, 0u);
    EXPECT_EQ(static_cast<std::size_t>(v["byteOffset"].integer()) % 4, 0u);
    const std::size_t bytes =
        static_cast<std::size_t>(a["count"].integer()) * 4u * static_cast<std::size_t>(components_of(a));
    EXPECT_GE(a["count"].integer(), 1);
    EXPECT_LE(offset + bytes, static_cast<std::size_t>(v["byteLength"].integer())) << "accessor " << i;
  }
}

TEST(ReplayWriter, NodesAreRootBodiesObjectsHeightfieldAndGround) {
  const ms::SceneDescription scene = two_body_scene();
  const Glb g = read_glb(replay(scene));
  // the root, 2 bodies, 3 objects (box, rock, arm), 1 heightfield, the ground
  EXPECT_EQ(g.json["nodes"].size(), 1 + scene.body_names.size() + scene.objects.size() + 1 + 1);
  EXPECT_EQ(g.json["scenes"][0]["nodes"].size(), 1u);
  const Json& root = g.json["nodes"][static_cast<std::size_t>(g.json["scenes"][0]["nodes"][0].integer())];
  // -90 deg about x: z up becomes y up
  const Eigen::Quaterniond q(root["rotation"][3].number, root["rotation"][0].number, root["rotation"][1].number,
                             root["rotation"][2].number);
  EXPECT_LT((q * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm(), 1e-6);
  EXPECT_LT((q * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX()).norm(), 1e-6);
  // root children: the bodies, the static rock, the heightfield, the ground
  EXPECT_EQ(root["children"].size(), 2u + 1u + 1u + 1u);
  const int arm = node_named(g.json, "arm \"A\"");
  ASSERT_GE(arm, 0);
  const Json& arm_node = g.json["nodes"][static_cast<std::size_t>(arm)];
  ASSERT_EQ(arm_node["children"].size(), 1u);
  const Json& arm_object = g.json["nodes"][static_cast<std::size_t>(arm_node["children"][0].integer())];
  EXPECT_EQ(arm_object["translation"][2].number, 0.3f);
  const Eigen::Quaterniond expected(scene.objects[2].local.rotation);
  EXPECT_NEAR(std::abs(arm_object["rotation"][1].number), std::abs(expected.y()), 1e-7);
  // two materials for the objects (grey, red), one for the heightfield, one for the ground
  EXPECT_EQ(g.json["materials"].size(), 4u);
  const Json& red = g.json["materials"][static_cast<std::size_t>(
      g.json["meshes"][static_cast<std::size_t>(arm_object["mesh"].integer())]["primitives"][0]["material"].integer())];
  EXPECT_EQ(red["pbrMetallicRoughness"]["baseColorFactor"][0].number, 0.9f);
  EXPECT_EQ(red["pbrMetallicRoughness"]["baseColorFactor"][1].number, 0.2f);
}

TEST(ReplayWriter, PositionBoundsAreTheMeshBounds) {
  const ms::SceneDescription scene = two_body_scene();
  const Glb g = read_glb(replay(scene));
  const int chassis = node_named(g.json, "chassis");
  const Json& box =
      g.json["nodes"]
            [static_cast<std::size_t>(g.json["nodes"][static_cast<std::size_t>(chassis)]["children"][0].integer())];
  const Json& prim = g.json["meshes"][static_cast<std::size_t>(box["mesh"].integer())]["primitives"][0];
  const Json& pos = g.json["accessors"][static_cast<std::size_t>(prim["attributes"]["POSITION"].integer())];
  const ms::SceneMesh& m = scene.meshes[0];
  ASSERT_EQ(static_cast<std::size_t>(pos["count"].integer()), m.vertices.size());
  Eigen::Vector3f lo = m.vertices[0], hi = m.vertices[0];
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(pos["min"][static_cast<std::size_t>(c)].number, static_cast<double>(lo[c]));
    EXPECT_EQ(pos["max"][static_cast<std::size_t>(c)].number, static_cast<double>(hi[c]));
  }
  EXPECT_FLOAT_EQ(hi.x(), 0.5f);  // the box's half extent (test_scenes.hpp)
  const int indices = prim["indices"].integer();
  ASSERT_EQ(static_cast<std::size_t>(g.json["accessors"][static_cast<std::size_t>(indices)]["count"].integer()),
            m.indices.size());
  for (std::size_t k = 0; k < m.indices.size(); ++k) EXPECT_EQ(g.index(indices, k), m.indices[k]);
  const int normal = prim["attributes"]["NORMAL"].integer();
  EXPECT_NEAR(g.f(normal, 0, 0), m.normals[0].normalized().x(), 1e-7);
}

TEST(ReplayWriter, AnimationHoldsThePosesGivenToFrame) {
  const Glb g = read_glb(replay(two_body_scene()));
  ASSERT_EQ(g.json["animations"].size(), 1u);
  EXPECT_EQ(g.json["animations"][0]["channels"].size(), 4u);  // translation + rotation per body
  const int arm = node_named(g.json, "arm \"A\"");
  const Json& tr = sampler_of(g.json, arm, "translation");
  EXPECT_EQ(tr["interpolation"].text, "LINEAR");
  const Json& input = g.json["accessors"][static_cast<std::size_t>(tr["input"].integer())];
  EXPECT_EQ(input["count"].integer(), kFrames);
  EXPECT_EQ(input["max"][0].number, static_cast<float>((kFrames - 1) * kDt));
  EXPECT_EQ(input["min"][0].number, 0.0);
  for (const int k : {0, 17, kFrames - 1}) {
    const ms::ScenePoses p = two_body_poses(k * kDt);
    EXPECT_EQ(g.f(tr["input"].integer(), static_cast<std::size_t>(k), 0), static_cast<float>(k * kDt));
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(g.f(tr["output"].integer(), static_cast<std::size_t>(k), c),
                static_cast<float>(p.bodies[1].translation[c]))
          << "frame " << k;
    const Json& rot = sampler_of(g.json, arm, "rotation");
    const int out = rot["output"].integer();
    const Eigen::Quaterniond q(g.f(out, static_cast<std::size_t>(k), 3), g.f(out, static_cast<std::size_t>(k), 0),
                               g.f(out, static_cast<std::size_t>(k), 1), g.f(out, static_cast<std::size_t>(k), 2));
    EXPECT_NEAR(q.norm(), 1.0, 1e-6);
    EXPECT_LT((q.toRotationMatrix() - p.bodies[1].rotation).norm(), 1e-6) << "frame " << k;
  }
}

TEST(ReplayWriter, RotationKeysStayOnOneSideForShortInterpolation) {
  // 2 rad/s about a fixed axis over 2 s turns through 4 rad: q flips sign past pi unless the writer keeps it
  const Glb g = read_glb(replay(two_body_scene()));
  const int out = sampler_of(g.json, node_named(g.json, "arm \"A\""), "rotation")["output"].integer();
  for (std::size_t k = 1; k < static_cast<std::size_t>(kFrames); ++k) {
    double dot = 0.0;
    for (int c = 0; c < 4; ++c) dot += static_cast<double>(g.f(out, k, c)) * g.f(out, k - 1, c);
    EXPECT_GT(dot, 0.0) << "frame " << k;
  }
}

TEST(ReplayWriter, HeightfieldIsCutAlongTheScenesDiagonal) {
  for (const auto diagonal : {ms::HeightfieldDiagonal::kOde, ms::HeightfieldDiagonal::kMirrored}) {
    ms::SceneDescription scene;
    scene.ground_plane = false;
    ms::SceneHeightfield hf;
    hf.samples_x = 3;
    hf.samples_y = 2;
    hf.size_x = 4.0;
    hf.size_y = 1.0;
    hf.centre = Eigen::Vector3d(10.0, 0.0, 0.5);
    hf.heights = {0.0f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f};
    hf.diagonal = diagonal;
    scene.heightfields.push_back(hf);
    const Glb g = read_glb(replay(scene, 1));
    ASSERT_EQ(g.json["meshes"].size(), 1u);
    const Json& prim = g.json["meshes"][0]["primitives"][0];
    const int pos = prim["attributes"]["POSITION"].integer(), idx = prim["indices"].integer();
    // sample (ix, iy) = vertex iy * 3 + ix at x = 8 + 2 ix, y = -0.5 + iy, z = 0.5 + height
    EXPECT_EQ(g.f(pos, 5, 0), 12.0f);
    EXPECT_EQ(g.f(pos, 5, 1), 0.5f);
    EXPECT_EQ(g.f(pos, 5, 2), 0.5f + 0.5f);
    ASSERT_EQ(g.json["accessors"][static_cast<std::size_t>(idx)]["count"].integer(), 2 * 2 * 3);
    // first cell: corners a = 0, b = 1, c = 3, d = 4; ODE cuts b-c, mirrored cuts a-d
    const std::vector<std::uint32_t> ode = {0, 1, 3, 4, 3, 1}, mirrored = {0, 1, 4, 0, 4, 3};
    for (std::size_t k = 0; k < 6; ++k)
      EXPECT_EQ(g.index(idx, k), (diagonal == ms::HeightfieldDiagonal::kOde ? ode : mirrored)[k]);
  }
}

TEST(ReplayWriter, GroundQuadCoversThePath) {
  ms::SceneDescription scene = mr::testing::box_scene();
  const Glb g = read_glb(replay(scene));
  const Json& ground = g.json["nodes"][static_cast<std::size_t>(node_named(g.json, "ground"))];
  const int pos =
      g.json["meshes"][static_cast<std::size_t>(ground["mesh"].integer())]["primitives"][0]["attributes"]["POSITION"]
          .integer();
  const Json& a = g.json["accessors"][static_cast<std::size_t>(pos)];
  const double last_x = mr::testing::box_poses((kFrames - 1) * kDt).bodies[0].translation.x();
  EXPECT_GT(a["max"][0].number, last_x + 10.0);
  EXPECT_LT(a["min"][0].number, -10.0);
  EXPECT_EQ(a["min"][2].number, 0.0);
  EXPECT_EQ(a["max"][2].number, 0.0);
}

TEST(ReplayWriter, SameRunSameBytes) {
  EXPECT_TRUE(replay(two_body_scene()) == replay(two_body_scene()));
  EXPECT_FALSE(replay(two_body_scene(), 10) == replay(two_body_scene(), 11));
}

TEST(ReplayWriter, NonFinitePosesRepeatThePreviousAndLateTimesAreDropped) {
  std::string file;
  mr::ReplayWriter w([&](const std::string& glb) { file = glb; });
  w.begin(two_body_scene());
  w.frame(two_body_poses(0.0));
  ms::ScenePoses bad = two_body_poses(0.1);
  bad.bodies[1].translation.x() = std::nan("");
  w.frame(bad);
  w.frame(two_body_poses(0.1));  // not after the previous frame: dropped
  EXPECT_EQ(w.end(), 2);
  const Glb g = read_glb(file);
  const int arm = node_named(g.json, "arm \"A\"");
  const int out = sampler_of(g.json, arm, "translation")["output"].integer();
  EXPECT_EQ(g.f(out, 1, 0), g.f(out, 0, 0));
  const int chassis_out = sampler_of(g.json, node_named(g.json, "chassis"), "translation")["output"].integer();
  EXPECT_EQ(g.f(chassis_out, 1, 0), static_cast<float>(bad.bodies[0].translation.x()));
}

TEST(ReplayWriter, NothingIsWrittenWithoutBegin) {
  int writes = 0;
  mr::ReplayWriter w([&](const std::string&) { ++writes; });
  w.frame(two_body_poses(0.0));
  EXPECT_EQ(w.end(), 0);
  EXPECT_EQ(writes, 0);
}

// counts begin / frame / end calls; optionally throws from end()
class CountingSink : public ms::FrameSink {
 public:
  explicit CountingSink(bool fail = false) : fail_(fail) {}
  void begin(const ms::SceneDescription&) override { ++begins; }
  void frame(const ms::ScenePoses&) override { ++frames; }
  int end() override {
    ++ends;
    if (fail_) throw std::runtime_error("disk full");
    return frames;
  }
  int begins = 0, frames = 0, ends = 0;

 private:
  bool fail_;
};

TEST(FanOutFrameSink, ForwardsToEverySinkAndCountsTheCountedOnes) {
  CountingSink counted, uncounted;
  mr::FanOutFrameSink fan;
  EXPECT_TRUE(fan.empty());
  fan.add(&counted, true);
  fan.add(&uncounted, false);
  fan.begin(two_body_scene());
  for (int k = 0; k < 5; ++k) fan.frame(two_body_poses(k * kDt));
  EXPECT_EQ(fan.end(), 5);
  EXPECT_EQ(uncounted.begins, 1);
  EXPECT_EQ(uncounted.frames, 5);
  EXPECT_EQ(uncounted.ends, 1);
}

TEST(FanOutFrameSink, EndsEverySinkWhenOneThrows) {
  CountingSink failing(true), after;
  mr::FanOutFrameSink fan;
  fan.add(&failing, false);
  fan.add(&after, true);
  fan.begin(two_body_scene());
  EXPECT_THROW(fan.end(), std::runtime_error);
  EXPECT_EQ(after.ends, 1);
}

}  // namespace
