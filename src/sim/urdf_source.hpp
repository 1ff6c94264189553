#pragma once
// Internal to the model loader: where its errors point (the URDF file and a line) and how its messages
// write names, numbers and vectors.

#include <Eigen/Core>
#include <algorithm>
#include <sstream>
#include <string>

#include "mobmanip/sim/error.hpp"

namespace mobmanip::sim::urdf_detail {

/// The URDF file as the caller named it; fail() throws the one-line InputError "FILE:LINE: message".
struct Source {
  std::string file;

  /// Throws "FILE:LINE: message", or "FILE: message" when `line` is 0 (no single element).
  [[noreturn]] void fail(int line, std::string message) const {
    std::replace(message.begin(), message.end(), '\n', ' ');  // one line, whatever a library said
    std::replace(message.begin(), message.end(), '\r', ' ');
    throw InputError(line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message);
  }
};

/// 'name', for messages.
inline std::string in_quotes(const std::string& s) {
  return "'" + s + "'";
}

/// A number as a stream writes it (6 significant digits).
inline std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// "x y z", for messages.
inline std::string format_vector(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

}  // namespace mobmanip::sim::urdf_detail
