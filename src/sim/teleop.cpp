// Teleoperation devices: the Linux joystick API and a raw-mode terminal keyboard.

#include "mobmanip/sim/teleop.hpp"

#include <fcntl.h>
#include <linux/joystick.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "mobmanip/angles.hpp"

namespace mobmanip::sim {

namespace {

// a tool key (i k j l u o) in joint mode: i / k turn the selected joint, j / l select another
void apply_joint_key(char key, TeleopInput& in) {
  const double turn = kDegToRad;
  switch (key) {
    case 'i': in.joint_step += turn; break;
    case 'k': in.joint_step -= turn; break;
    case 'j': --in.joint; break;
    case 'l': ++in.joint; break;
    default: break;
  }
}

}  // namespace

void apply_teleop_key(char key, TeleopInput& in) {
  const double step = 0.1, jog = 0.01;
  if (in.joint_mode && key != '\0' && std::strchr("ikjluo", key)) {  // u / o: nothing
    apply_joint_key(key, in);
    return;
  }
  switch (key) {
    case 'w':
    case 'W':
    case 'A': in.forward = std::min(1.0, in.forward + step); break;  // 'A': up arrow
    case 's':
    case 'S':
    case 'B': in.forward = std::max(-1.0, in.forward - step); break;  // 'B': down arrow
    case 'a':
    case 'D': in.turn = std::min(1.0, in.turn + step); break;  // 'D': left arrow
    case 'd':
    case 'C': in.turn = std::max(-1.0, in.turn - step); break;  // 'C': right arrow
    case ' ': in.forward = in.turn = 0.0; break;
    case 'i': in.tool_step.x() += jog; break;
    case 'k': in.tool_step.x() -= jog; break;
    case 'j': in.tool_step.y() += jog; break;
    case 'l': in.tool_step.y() -= jog; break;
    case 'u': in.tool_step.z() += jog; break;
    case 'o': in.tool_step.z() -= jog; break;
    case 'm': in.joint_mode = !in.joint_mode; break;
    case 'q':
    case 'Q': in.quit = true; break;
    default: break;
  }
}

void apply_teleop_joystick_event(int type, int number, int value, TeleopInput& in) {
  const double v = std::clamp(value / 32767.0, -1.0, 1.0);
  const double dead = std::fabs(v) < 0.08 ? 0.0 : v;  // a dead band around the sticks' centre
  if ((type & ~JS_EVENT_INIT) == JS_EVENT_AXIS) {
    switch (number) {
      case 0: in.turn = -dead; break;     // stick right = turn right
      case 1: in.forward = -dead; break;  // stick up (negative) = forward
      case 3: in.tool_rate.y() = -dead; break;
      case 4: in.tool_rate.x() = -dead; break;
      case 2: in.tool_rate.z() = -0.5 * (v + 1.0); break;  // triggers rest at -1
      case 5: in.tool_rate.z() = 0.5 * (v + 1.0); break;
      default: break;
    }
  } else if ((type & ~JS_EVENT_INIT) == JS_EVENT_BUTTON && value) {
    if (number == 0) in.forward = in.turn = 0.0;
    if (number == 1) in.quit = true;
    if (number == 2) in.joint_mode = !in.joint_mode;
    if (number == 4 && in.joint_mode) --in.joint;
    if (number == 5 && in.joint_mode) ++in.joint;
  }
}

namespace {

class Joystick : public TeleopDevice {
 public:
  Joystick(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  ~Joystick() override { ::close(fd_); }
  void poll(TeleopInput& in) override {
    js_event e;
    while (::read(fd_, &e, sizeof e) == static_cast<ssize_t>(sizeof e))
      apply_teleop_joystick_event(e.type, e.number, e.value, in);
  }
  std::string name() const override { return "joystick " + path_; }

 private:
  int fd_;
  std::string path_;
};

class Keyboard : public TeleopDevice {
 public:
  Keyboard() {
    tcgetattr(STDIN_FILENO, &saved_);
    termios raw = saved_;
    raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    tcsetattr(STDIN_FILENO, TCSANOW, &raw);
    flags_ = fcntl(STDIN_FILENO, F_GETFL);
    fcntl(STDIN_FILENO, F_SETFL, flags_ | O_NONBLOCK);
  }
  ~Keyboard() override {
    tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
    fcntl(STDIN_FILENO, F_SETFL, flags_);
  }
  void poll(TeleopInput& in) override {
    char buf[64];
    ssize_t n;
    while ((n = ::read(STDIN_FILENO, buf, sizeof buf)) > 0) {
      for (ssize_t i = 0; i < n; ++i) {
        const char c = buf[i];
        if (escape_ == 1) {
          escape_ = c == '[' ? 2 : 0;
          continue;
        }
        if (escape_ == 2) {  // ESC [ A..D: the arrows
          escape_ = 0;
          if (c >= 'A' && c <= 'D') apply_teleop_key(c, in);
          continue;
        }
        if (c == 27) {
          escape_ = 1;
          continue;
        }
        if (c >= 'A' && c <= 'D') continue;  // capital A-D only mean arrows
        apply_teleop_key(c, in);
      }
    }
  }
  std::string name() const override { return "keyboard"; }

 private:
  termios saved_{};
  int flags_ = 0;
  int escape_ = 0;
};

}  // namespace

std::unique_ptr<TeleopDevice> TeleopDevice::open(const std::string& kind) {
  if (kind == "none") return nullptr;
  if (kind == "auto" || kind == "joystick") {
    for (int i = 0; i < 4; ++i) {
      const std::string path = "/dev/input/js" + std::to_string(i);
      const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK);
      if (fd >= 0) return std::make_unique<Joystick>(fd, path);
    }
    if (kind == "joystick") return nullptr;
  }
  if (isatty(STDIN_FILENO)) return std::make_unique<Keyboard>();
  return nullptr;
}

CombinedTeleopDevice::CombinedTeleopDevice(std::vector<std::unique_ptr<TeleopDevice>> devices)
    : devices_(std::move(devices)) {}

void CombinedTeleopDevice::poll(TeleopInput& input) {
  for (const std::unique_ptr<TeleopDevice>& d : devices_) d->poll(input);
}

std::string CombinedTeleopDevice::name() const {
  std::string names;
  for (const std::unique_ptr<TeleopDevice>& d : devices_) names += (names.empty() ? "" : " + ") + d->name();
  return names;
}

std::string teleop_unavailable_reason(const std::string& kind) {
  if (kind == "none") return "the device is none";
  const std::string joystick = "no joystick at /dev/input/js0..3";
  const std::string keyboard = "stdin is not a terminal";
  if (kind == "joystick") return joystick;
  if (kind == "keyboard") return keyboard;
  return joystick + " and " + keyboard;
}

}  // namespace mobmanip::sim
