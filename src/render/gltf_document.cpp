// Assembling a glTF 2.0 document and writing it as a .glb.

#include "gltf_document.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace mobmanip::render::gltf {
namespace {

constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr std::uint32_t kMagic = 0x46546C67u;      // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534Au;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942u;   // "BIN\0"

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

// little-endian bytes of 32-bit values, whatever the machine's order
template <typename T>
std::string le_bytes(const T* data, std::size_t n) {
  static_assert(sizeof(T) == 4, "32-bit components only");
  std::string out;
  out.reserve(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, &data[i], 4);
    put_u32(out, bits);
  }
  return out;
}

const char* type_name(int components) {
  switch (components) {
    case 1: return "SCALAR";
    case 3: return "VEC3";
    case 4: return "VEC4";
    default: throw std::invalid_argument("glTF accessor: unsupported component count");
  }
}

template <typename T>
std::string array(const std::vector<T>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) s += ',';
    if constexpr (std::is_same_v<T, std::string>) {
      s += values[i];
    } else {
      s += number(static_cast<double>(values[i]));
    }
  }
  return s + "]";
}

std::string vector_json(const float* v, int n) {
  return array(std::vector<float>(v, v + n));
}

std::string node_json(const Node& n) {
  std::string s = "{\"name\":" + quoted(n.name);
  if (n.mesh >= 0) s += ",\"mesh\":" + std::to_string(n.mesh);
  if (!n.translation.isZero(0.0f)) s += ",\"translation\":" + vector_json(n.translation.data(), 3);
  if (n.rotation != Eigen::Vector4f(0.0f, 0.0f, 0.0f, 1.0f)) s += ",\"rotation\":" + vector_json(n.rotation.data(), 4);
  if (!n.children.empty()) s += ",\"children\":" + array(n.children);
  return s + "}";
}

// `"key":[...]` and a comma, or nothing for an empty list (glTF arrays are never empty)
std::string member(const char* key, const std::vector<std::string>& items) {
  return items.empty() ? std::string() : "\"" + std::string(key) + "\":" + array(items) + ",";
}

}  // namespace

std::string number(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("glTF: a number that is not finite");
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string quoted(const std::string& text) {
  static const char* const kHex = "0123456789abcdef";
  std::string s = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      s += '\\';
      s += c;
    } else if (u < 0x20) {
      s += "\\u00";
      s += kHex[u >> 4];
      s += kHex[u & 0xf];
    } else {
      s += c;
    }
  }
  return s + "\"";
}

int Document::add_view(const std::string& bytes, int target) {
  std::string v =
      "{\"buffer\":0,\"byteOffset\":" + std::to_string(bin_.size()) + ",\"byteLength\":" + std::to_string(bytes.size());
  if (target != kNoTarget) v += ",\"target\":" + std::to_string(target);
  views_.push_back(v + "}");
  bin_ += bytes;  // every component is 4 bytes: each view starts 4-aligned
  return static_cast<int>(views_.size()) - 1;
}

int Document::add_floats(const float* data, std::size_t count, int components, int target, bool bounds) {
  const auto n = count * static_cast<std::size_t>(components);
  const int view = add_view(le_bytes(data, n), target);
  std::string a = "{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" + std::to_string(kFloat) +
                  ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type_name(components) + "\"";
  if (bounds) {
    std::vector<float> lo(static_cast<std::size_t>(components), std::numeric_limits<float>::infinity());
    std::vector<float> hi(lo.size(), -std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < n; ++i) {
      lo[i % lo.size()] = std::min(lo[i % lo.size()], data[i]);
      hi[i % hi.size()] = std::max(hi[i % hi.size()], data[i]);
    }
    a += ",\"min\":" + array(lo) + ",\"max\":" + array(hi);
  }
  accessors_.push_back(a + "}");
  return static_cast<int>(accessors_.size()) - 1;
}

int Document::add_indices(const std::uint32_t* data, std::size_t count) {
  const int view = add_view(le_bytes(data, count), kElementArrayBuffer);
  accessors_.push_back("{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" +
                       std::to_string(kUnsignedInt) + ",\"count\":" + std::to_string(count) + ",\"type\":\"SCALAR\"}");
  return static_cast<int>(accessors_.size()) - 1;
}

int Document::material(const Eigen::Vector4f& rgba) {
  const auto it = std::find(colours_.begin(), colours_.end(), rgba);
  if (it != colours_.end()) return static_cast<int>(it - colours_.begin());
  const Eigen::Vector4f c = rgba.cwiseMax(0.0f).cwiseMin(1.0f);
  std::string m = "{\"pbrMetallicRoughness\":{\"baseColorFactor\":" + vector_json(c.data(), 4) +
                  ",\"metallicFactor\":0,\"roughnessFactor\":0.9}";
  if (c.w() < 1.0f) m += ",\"alphaMode\":\"BLEND\"";
  materials_.push_back(m + "}");
  colours_.push_back(rgba);
  return static_cast<int>(colours_.size()) - 1;
}

int Document::add_mesh(int position, int normal, int indices, int material) {
  std::string attributes = "{\"POSITION\":" + std::to_string(position);
  if (normal >= 0) attributes += ",\"NORMAL\":" + std::to_string(normal);
  meshes_.push_back("{\"primitives\":[{\"attributes\":" + attributes + "},\"indices\":" + std::to_string(indices) +
                    ",\"material\":" + std::to_string(material) + ",\"mode\":4}]}");
  return static_cast<int>(meshes_.size()) - 1;
}

int Document::add_node(Node node) {
  nodes_.push_back(std::move(node));
  return static_cast<int>(nodes_.size()) - 1;
}

void Document::animate(int node, const char* path, int input, int output) {
  channels_.push_back("{\"sampler\":" + std::to_string(samplers_.size()) +
                      ",\"target\":{\"node\":" + std::to_string(node) + ",\"path\":\"" + path + "\"}}");
  samplers_.push_back("{\"input\":" + std::to_string(input) +
                      ",\"interpolation\":\"LINEAR\",\"output\":" + std::to_string(output) + "}");
}

std::string Document::json(const std::string& scene_name, const std::string& animation_name) const {
  std::vector<std::string> nodes, buffers, animations;
  for (const Node& n : nodes_) nodes.push_back(node_json(n));
  if (!bin_.empty()) buffers.push_back("{\"byteLength\":" + std::to_string(bin_.size()) + "}");
  if (!channels_.empty())
    animations.push_back("{\"name\":" + quoted(animation_name) + ",\"channels\":" + array(channels_) +
                         ",\"samplers\":" + array(samplers_) + "}");
  std::string j = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"mobmanip replay_writer\"},";
  if (!nodes_.empty()) j += "\"scene\":0,\"scenes\":[{\"name\":" + quoted(scene_name) + ",\"nodes\":[0]}],";
  j += member("nodes", nodes) + member("meshes", meshes_) + member("materials", materials_) +
       member("accessors", accessors_) + member("bufferViews", views_) + member("buffers", buffers) +
       member("animations", animations);
  j.back() = '}';  // the asset member always ends in a comma
  return j;
}

std::string Document::glb(const std::string& scene_name, const std::string& animation_name) const {
  std::string j = json(scene_name, animation_name);
  j.append((4 - j.size() % 4) % 4, ' ');
  std::string bin = bin_;
  bin.append((4 - bin.size() % 4) % 4, '\0');
  const std::size_t total = 12 + 8 + j.size() + (bin.empty() ? 0 : 8 + bin.size());
  if (total > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("glTF: a .glb over 4 GiB");
  std::string out;
  out.reserve(total);
  put_u32(out, kMagic);
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(total));
  put_u32(out, static_cast<std::uint32_t>(j.size()));
  put_u32(out, kChunkJson);
  out += j;
  if (!bin.empty()) {
    put_u32(out, static_cast<std::uint32_t>(bin.size()));
    put_u32(out, kChunkBin);
    out += bin;
  }
  return out;
}

}  // namespace mobmanip::render::gltf
