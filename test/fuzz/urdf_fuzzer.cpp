// Fuzz harness: a URDF through load_rover_model, meshes included, then a few ODE steps of the models it
// accepts on flat ground. load_rover_model reads a file, so the input is written to
// <scratch>/urdf/input.urdf, beside <scratch>/meshes, a link to the repository's meshes/: the mesh
// names of urdf/rover.urdf (../meshes/x.obj, package://mobmanip/meshes/x.obj) resolve to the real
// meshes. The mesh bytes themselves are mesh_fuzzer.cpp's subject.
//
// Findings: a crash, a sanitizer report, an exception other than InputError, an InputError message that
// does not start with "FILE:" or spans lines, or an ODE failure on a model the loader accepted.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_common.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/world.hpp"

namespace {

using namespace mobmanip;
namespace fs = std::filesystem;

/// The scratch URDF path, with the meshes link beside its folder.
const std::string& input_path() {
  static const std::string path = [] {
    const fs::path dir = fuzz::scratch_dir("urdf");
    std::error_code ec;
    fs::create_directories(dir / "urdf", ec);
    fs::create_directory_symlink(fs::path(fuzz::source_dir()) / "meshes", dir / "meshes", ec);
    if (ec) fuzz::fail("cannot link the meshes into " + dir.string() + ": " + ec.message());
    return (dir / "urdf" / "input.urdf").string();
  }();
  return path;
}

/// Flat ground, the rover at the origin.
const sim::WorldDescription& flat_world() {
  static const sim::WorldDescription world = [] {
    fuzz::write_file(input_path(), "");  // parse_world checks that the rover's file exists
    return sim::parse_world("<world name=\"fuzz_urdf\" duration=\"1\">\n  <rover urdf=\"" + input_path() +
                                "\"/>\n  <ground height=\"0\"/>\n</world>\n",
                            fuzz::scratch_dir("urdf") + "/fuzz_urdf.world");
  }();
  return world;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const sim::WorldDescription& world = flat_world();
  fuzz::write_file(input_path(), fuzz::as_text(data, size));
  sim::RoverModel model;
  try {
    model = sim::load_rover_model(input_path());
  } catch (const sim::InputError& e) {
    fuzz::check_message(e.what(), input_path() + ":");
    return 0;
  }
  fuzz::simulate_briefly(world, model);
  return 0;
}
