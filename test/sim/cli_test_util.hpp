#pragma once
// Helpers of the rover_sim command-line tests: run it (ROVER_SIM_EXE, the built program) with arguments
// through the shell and keep its exit status, stdout and stderr; read a file whole; a bad input's one line.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "sim_test_util.hpp"

namespace mobmanip::sim::test {

struct Result {
  int status = -1;
  std::string out, err;
};

inline Result run_cli(const std::string& args) {
  const std::string err_file = temp_file("cli_err.txt", "");
  const std::string cmd = std::string(ROVER_SIM_EXE) + " " + args + " 2>" + err_file;
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// exit status 2 with one line on stderr that holds `needle`
inline void expect_bad_input(const Result& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  // one line
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

}  // namespace mobmanip::sim::test
