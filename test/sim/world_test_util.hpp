#pragma once
// Helpers of the world file tests (world_loader_test, world_parameters_test, soil_reader_test): a world's
// parse error, and the check that it is one line at FILE:LINE.

#include <gtest/gtest.h>

#include <string>

#include "mobmanip/sim/error.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {

// the InputError message of parsing `xml`, or "" when it parsed
inline std::string parse_error(const std::string& xml) {
  try {
    parse_world(xml, source_path("worlds/bad.world"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline const std::string kRover = "  <rover urdf=\"../urdf/rover.urdf\"/>\n";

inline void expect_error_at(const std::string& xml, int line, const std::string& needle) {
  const std::string msg = parse_error(xml);
  ASSERT_FALSE(msg.empty()) << "no error for:\n" << xml;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_NE(msg.find("bad.world:" + std::to_string(line) + ": "), std::string::npos) << msg;
  EXPECT_NE(msg.find(needle), std::string::npos) << msg;
}

}  // namespace mobmanip::sim::test
