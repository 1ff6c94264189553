#pragma once
/// \file
/// \brief The error type of mobmanip_sim's input edges (URDF, meshes, world files, CLI values).

#include <stdexcept>
#include <string>

namespace mobmanip::sim {

/// \brief Bad user input. what() is one line: "FILE:LINE: message" (or "FILE: message" when no line is
/// known, or "option --x: message" for command-line values). The CLI maps it to exit status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mobmanip::sim
