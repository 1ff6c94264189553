#pragma once
// A virtual X server for the viewer's tests: Xvfb started on a free display (-displayfd), DISPLAY set for
// this process, the server stopped at the end. Tests skip, saying why, when Xvfb is not installed.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace mobmanip::test {

class Xvfb {
 public:
  /// Starts Xvfb (1920x1080, 24 bits; no reset when its last client leaves, which would refuse the next
  /// test's connection); ok() tells whether it runs, why() why not.
  Xvfb() {
    if (access("/usr/bin/Xvfb", X_OK) != 0) {
      why_ = "Xvfb is not installed (apt-get install xvfb; scripts/install_deps.sh --with-xvfb)";
      return;
    }
    int fds[2];
    if (pipe(fds) != 0) {
      why_ = "pipe() failed";
      return;
    }
    pid_ = fork();
    if (pid_ == 0) {
      close(fds[0]);
      const int null_fd = open("/dev/null", O_WRONLY);
      dup2(null_fd, 2);
      const std::string fd = std::to_string(fds[1]);
      execl("/usr/bin/Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp",
            "-noreset", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    std::string number;
    char c = 0;
    while (read(fds[0], &c, 1) == 1 && c != '\n') number.push_back(c);  // written once the server listens
    close(fds[0]);
    if (number.empty()) {
      why_ = "Xvfb did not start";
      return;
    }
    display_ = ":" + number;
    setenv("DISPLAY", display_.c_str(), 1);
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;

  bool ok() const { return !display_.empty(); }
  const std::string& why() const { return why_; }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_, why_;
};

}  // namespace mobmanip::test
