#pragma once
/// \file
/// \brief The error types of mobmanip_sim's edges: bad input (URDF, meshes, world files, CLI values) and
/// failed output (a file that could not be written).

#include <stdexcept>
#include <string>

namespace mobmanip::sim {

/// \brief `text` made into one line: control characters (newlines, tabs, ...) become `\n`, `\t` or
/// `\xHH`, so a message that echoes a user's value never spans two lines.
inline std::string one_line(const std::string& text) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

/// \brief Bad user input. what() is one line: "FILE:LINE: message" (or "FILE: message" when no line is
/// known, or "option --x: message" for command-line values). The CLI maps it to exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(one_line(message)) {}
};

/// \brief An output that could not be written (disk full, a closed pipe, a vanished folder). what() is
/// one line naming the file and the reason. The CLI maps it to exit status 1.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(one_line(message)) {}
};

}  // namespace mobmanip::sim
