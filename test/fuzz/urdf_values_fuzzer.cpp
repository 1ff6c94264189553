// Fuzz harness: the numbers of a valid rover. Mutating a whole URDF (urdf_fuzzer.cpp) mostly breaks its
// XML or the rover's structure, so few inputs get as far as the simulator; here the structure stays and
// only numbers change. The values of urdf/rover.urdf's numeric attributes (xyz, rpy, size, radius, mass,
// inertia, limits, ...: every attribute value made of number characters, in document order) are numbered
// from 0, and each input line `K=VALUE` replaces value K (modulo their count) by VALUE; '"', '<' and '&'
// in VALUE become spaces, so the XML stays well formed. The edited URDF then goes through
// fuzz::check_urdf: loaded, and simulated when accepted.
//
// An input names values by their number in urdf/rover.urdf as it is: when that file changes, an old input
// edits other numbers (it still runs). A finding is therefore also kept as the whole edited URDF in
// regression/urdf/.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_common.hpp"

namespace {

using namespace mobmanip;

/// [begin, end) of one attribute value in the URDF text.
struct Slot {
  std::size_t begin, end;
};

struct Rover {
  std::string text;
  std::vector<Slot> slots;
};

const Rover& rover() {
  static const Rover r = [] {
    Rover out;
    std::ifstream in(fuzz::source_dir() + "/urdf/rover.urdf", std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    out.text = s.str();
    const std::string numeric = "0123456789+-.eE \t";
    for (std::size_t p = out.text.find("=\"", out.text.find("<robot")); p != std::string::npos;
         p = out.text.find("=\"", p + 2)) {
      const std::size_t begin = p + 2, end = out.text.find('"', begin);
      if (end == std::string::npos) break;
      const std::string value = out.text.substr(begin, end - begin);
      if (!value.empty() && value.find_first_not_of(numeric) == std::string::npos) out.slots.push_back({begin, end});
    }
    if (out.slots.empty()) fuzz::fail("urdf/rover.urdf has no numeric attributes");
    return out;
  }();
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Rover& r = rover();
  std::map<std::size_t, std::string> edits;  // slot -> new value
  std::istringstream lines(fuzz::as_text(data, size));
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t eq = line.find('=');
    if (eq == 0 || eq == std::string::npos || eq > 9 ||
        line.find_first_not_of("0123456789") < eq)
      continue;
    std::string value = line.substr(eq + 1);
    for (char& c : value)
      if (c == '"' || c == '<' || c == '&') c = ' ';
    edits[std::stoul(line.substr(0, eq)) % r.slots.size()] = value;
  }
  std::string urdf;
  urdf.reserve(r.text.size() + size);
  std::size_t copied = 0;
  for (const auto& [k, value] : edits) {
    urdf.append(r.text, copied, r.slots[k].begin - copied);
    urdf += value;
    copied = r.slots[k].end;
  }
  urdf.append(r.text, copied, std::string::npos);
  fuzz::check_urdf(urdf);
  return 0;
}
