// Fuzz harness: one mesh file through the model loader's mesh path (assimp's import, triangulation and
// normals, then the loader's own transform, normal, degenerate-triangle and extent checks), and, when the
// loader accepts it, as a collision trimesh in a few ODE steps.
//
// Why a harness of its own: the URDF harness mutates XML, which never changes a mesh's bytes. Here the
// input is the mesh: it is written to <scratch>/input.ply when it starts as a PLY file does (the format of
// the project's meshes), else to <scratch>/input.obj, and <scratch>/rover_ply.urdf or rover_obj.urdf is
// urdf/rover.urdf without its visual meshes and with that file as a visual and a collision of base_link, so
// each run imports one mesh (not fourteen) and a good mesh still gives a whole rover to simulate.
//
// Findings: a crash, a sanitizer report (assimp's known leaks on some malformed OBJ files are
// suppressed, test/fuzz/lsan.supp), an exception other than InputError, an InputError message that does
// not start with "FILE:" or spans lines, a mesh that is accepted but not well formed (indices out of
// range, a non-finite vertex, a normal that is not of unit length), or an ODE failure.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "fuzz_common.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/world.hpp"

namespace {

using namespace mobmanip;

struct Paths {
  std::string mesh, urdf;
};

/// Writes, once per extension, the one-mesh rover whose mesh is <scratch>/input.EXT.
Paths one_mesh_rover(const std::string& extension) {
  const std::string dir = fuzz::scratch_dir("mesh");
  std::ifstream in(fuzz::source_dir() + "/urdf/rover.urdf", std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  for (std::size_t open = urdf.find("<visual>"); open != std::string::npos; open = urdf.find("<visual>", open)) {
    const std::size_t close = urdf.find("</visual>", open);
    if (close == std::string::npos) fuzz::fail("urdf/rover.urdf: a <visual> without </visual>");
    urdf.erase(open, close + 9 - open);
  }
  const std::string base = "<link name=\"base_link\">";
  const std::size_t at = urdf.find(base);
  if (at == std::string::npos) fuzz::fail("urdf/rover.urdf has no base_link");
  const std::string file = "input." + extension;
  urdf.insert(at + base.size(), "<visual><geometry><mesh filename=\"" + file + "\"/></geometry></visual>" +
                                    "<collision><geometry><mesh filename=\"" + file + "\"/></geometry></collision>");
  Paths out{dir + "/" + file, dir + "/rover_" + extension + ".urdf"};
  fuzz::write_file(out.urdf, urdf);
  return out;
}

/// The slot for `data`: PLY when it starts with the PLY magic line, OBJ otherwise.
const Paths& paths(const std::string& data) {
  static const Paths obj = one_mesh_rover("obj"), ply = one_mesh_rover("ply");
  return data.compare(0, 4, "ply\n") == 0 || data.compare(0, 5, "ply\r\n") == 0 ? ply : obj;
}

const sim::WorldDescription& flat_world() {
  static const sim::WorldDescription world = [] {
    (void)paths("");  // the world names a one-mesh rover, which must exist
    return sim::parse_world(
        "<world name=\"fuzz_mesh\" duration=\"1\">\n  <rover urdf=\"rover_obj.urdf\"/>\n"
        "  <ground height=\"0\"/>\n</world>\n",
        fuzz::scratch_dir("mesh") + "/fuzz_mesh.world");
  }();
  return world;
}

void check_mesh(const sim::Mesh& mesh) {
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) fuzz::fail("an accepted mesh has no whole triangles");
  if (mesh.normals.size() != mesh.vertices.size()) fuzz::fail("an accepted mesh has not one normal per vertex");
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) fuzz::fail("an accepted mesh has a non-finite vertex");
  for (std::uint32_t i : mesh.indices) {
    if (i >= mesh.vertices.size()) fuzz::fail("an accepted mesh has a vertex index out of range");
    if (!(std::fabs(mesh.normals[i].norm() - 1.0f) < 1e-3f)) fuzz::fail("an accepted mesh has a normal of length != 1");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::as_text(data, size);
  const Paths& p = paths(text);
  const sim::WorldDescription& world = flat_world();
  fuzz::write_file(p.mesh, text);
  sim::RoverModel model;
  try {
    model = sim::load_rover_model(p.urdf);
  } catch (const sim::InputError& e) {
    fuzz::check_message(e.what(), p.urdf + ":");
    return 0;
  }
  if (model.meshes.size() != 1) fuzz::fail("the one-mesh rover has " + std::to_string(model.meshes.size()) + " meshes");
  check_mesh(model.meshes[0]);
  fuzz::simulate_briefly(world, model);
  return 0;
}
