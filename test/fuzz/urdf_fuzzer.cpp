// Fuzz harness: a URDF through load_rover_model, meshes included, then a few ODE steps of the models it
// accepts on flat ground (fuzz::check_urdf). The mesh names of urdf/rover.urdf resolve to the real
// meshes; the mesh bytes themselves are mesh_fuzzer.cpp's subject, and the numbers of a valid rover
// urdf_values_fuzzer.cpp's.
//
// Findings: a crash, a sanitizer report, an exception other than InputError, an InputError message that
// does not start with "FILE:" or spans lines, or an ODE failure on a model the loader accepted.

#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mobmanip::fuzz::check_urdf(mobmanip::fuzz::as_text(data, size));
  return 0;
}
