// Shared pieces of the fuzz harnesses; see fuzz_common.hpp.
#include "fuzz_common.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/simulation.hpp"

namespace mobmanip::fuzz {

namespace fs = std::filesystem;

const std::string& source_dir() {
  static const std::string dir = MOBMANIP_SOURCE_DIR;
  return dir;
}

std::string as_text(const std::uint8_t* data, std::size_t size) {
  return size == 0 ? std::string() : std::string(reinterpret_cast<const char*>(data), size);
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) fail("cannot write the scratch file " + path);
}

namespace {

// the scratch folders of this process, removed at exit
std::map<std::string, std::string>& scratch_folders() {
  static std::map<std::string, std::string> folders;
  return folders;
}

void remove_scratch_folders() {
  for (const auto& entry : scratch_folders()) {
    std::error_code ec;
    fs::remove_all(entry.second, ec);
  }
}

}  // namespace

const std::string& scratch_dir(const std::string& name) {
  auto& folders = scratch_folders();
  const auto it = folders.find(name);
  if (it != folders.end()) return it->second;
  if (folders.empty()) std::atexit(remove_scratch_folders);
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path(ec) / ("mobmanip_fuzz_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) fail("cannot make the scratch folder " + dir.string() + ": " + ec.message());
  return folders[name] = dir.string();
}

void fail(const std::string& what) {
  std::fprintf(stderr, "\nfuzz check failed: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

void check_message(const std::string& message, const std::string& prefix) {
  if (message.compare(0, prefix.size(), prefix) != 0 || message.size() <= prefix.size())
    fail("the InputError message does not start with '" + prefix + "' and go on: '" + message + "'");
  if (message.find_first_of("\r\n") != std::string::npos)
    fail("the InputError message spans more than one line: '" + message + "'");
}

void simulate_briefly(sim::WorldDescription world, const sim::RoverModel& model) {
  for (auto& rocks : world.rocks) rocks.count = std::min(rocks.count, 8);
  for (auto& h : world.heightfields) {
    if (!h.png.empty()) continue;
    h.samples_x = std::min(h.samples_x, 65);
    h.samples_y = std::min(h.samples_y, 65);
  }
  try {
    sim::Simulation simulation(world, model);
    sim::RoverCommand command;
    command.wheel_rate.fill(2.0);
    command.steer.fill(0.3);
    simulation.set_command(command);
    for (int i = 0; i < 20; ++i) simulation.step();
    (void)simulation.finite();
  } catch (const sim::InputError& e) {
    check_message(e.what(), "");
  }
}

namespace {

/// The scratch URDF path, with the meshes link beside its folder.
const std::string& urdf_input_path() {
  static const std::string path = [] {
    const fs::path dir = scratch_dir("urdf");
    std::error_code ec;
    fs::create_directories(dir / "urdf", ec);
    fs::create_directory_symlink(fs::path(source_dir()) / "meshes", dir / "meshes", ec);
    if (ec) fail("cannot link the meshes into " + dir.string() + ": " + ec.message());
    return (dir / "urdf" / "input.urdf").string();
  }();
  return path;
}

/// Flat ground, the rover at the origin.
const sim::WorldDescription& flat_world() {
  static const sim::WorldDescription world = [] {
    write_file(urdf_input_path(), "");  // parse_world checks that the rover's file exists
    return sim::parse_world("<world name=\"fuzz_urdf\" duration=\"1\">\n  <rover urdf=\"" + urdf_input_path() +
                                "\"/>\n  <ground height=\"0\"/>\n</world>\n",
                            scratch_dir("urdf") + "/fuzz_urdf.world");
  }();
  return world;
}

}  // namespace

void check_urdf(const std::string& urdf) {
  const sim::WorldDescription& world = flat_world();
  write_file(urdf_input_path(), urdf);
  sim::RoverModel model;
  try {
    model = sim::load_rover_model(urdf_input_path());
  } catch (const sim::InputError& e) {
    check_message(e.what(), urdf_input_path() + ":");
    return;
  }
  simulate_briefly(world, model);
}

}  // namespace mobmanip::fuzz
