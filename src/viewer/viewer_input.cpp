// The live viewer's controls: input events -> camera, clock, toggles and teleop keys (no window here).

#include "mobmanip/viewer/viewer_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mobmanip::viewer {
namespace {

constexpr double kOrbitRadPerPixel = 0.008;
constexpr double kPanPerPixel = 0.0015;  // of the distance
constexpr double kZoomPerNotch = 0.88;
constexpr double kZoomPerPixel = 0.005;  // right drag: exp(dy * this)
constexpr double kMinPitch = -0.2, kMaxPitch = 1.55;
constexpr double kMinDistance = 0.3, kMaxDistance = 300.0;
constexpr double kMinScale = 1.0 / 16.0, kMaxScale = 8.0;

bool is_orbit(int camera) {
  return camera == kCameraFollow || camera == kCameraFree;
}

// the teleop task's key code of a viewer key, 0 when it is not a teleop key
char teleop_code(int key) {
  switch (key) {
    case kKeyUp: return 'A';
    case kKeyDown: return 'B';
    case kKeyRight: return 'C';
    case kKeyLeft: return 'D';
    default: break;
  }
  if (key > 0 && key < 128 && std::strchr("wsadWSQq ijkloum", key)) return static_cast<char>(key);
  return 0;
}

// the orbit camera the mouse moves: the one shown, or the follow / free camera at the view shown
void take_orbit(const InputContext& ctx, ViewerControls& c) {
  if (is_orbit(c.camera)) return;
  const bool world = c.camera >= kCameraWorld;
  c.orbit = OrbitCamera::from_view(ctx.view, world ? Eigen::Vector3d::Zero() : ctx.focus);
  c.camera = world ? kCameraFree : kCameraFollow;
}

void zoom(double factor, ViewerControls& c) {
  c.orbit.distance = std::clamp(c.orbit.distance * factor, kMinDistance, kMaxDistance);
}

void drag(const InputEvent& e, const InputContext& ctx, ViewerControls& c) {
  const double dx = e.x - c.last_x, dy = e.y - c.last_y;
  c.last_x = e.x;
  c.last_y = e.y;
  if (dx == 0.0 && dy == 0.0) return;
  take_orbit(ctx, c);
  OrbitCamera& o = c.orbit;
  if (c.drag_pan) {  // the ground is grabbed: it follows the pointer, the centre moves against it
    const Eigen::Vector3d right(-std::sin(o.yaw), std::cos(o.yaw), 0.0);
    const Eigen::Vector3d ahead(-std::cos(o.yaw), -std::sin(o.yaw), 0.0);
    const double k = kPanPerPixel * o.distance;
    o.centre += k * (dy * ahead - dx * right);
  } else if (c.drag_button == kButtonRight) {
    zoom(std::exp(dy * kZoomPerPixel), c);
  } else {
    o.yaw -= dx * kOrbitRadPerPixel;
    o.pitch = std::clamp(o.pitch + dy * kOrbitRadPerPixel, kMinPitch, kMaxPitch);
  }
  c.view_changed = true;
}

void next_camera(const InputContext& ctx, ViewerControls& c) {
  const int count = kCameraWorld + ctx.world_cameras;
  const int next = (c.camera + 1) % count;
  if (c.camera == kCameraFollow && next == kCameraFree) c.orbit.centre += ctx.focus;  // the same view, now fixed
  if (next == kCameraFollow) c.orbit = OrbitCamera{};
  c.camera = next;
  c.view_changed = true;
}

bool toggle(bool& overlay, ViewerControls& c) {
  overlay = !overlay;
  c.view_changed = true;
  return true;
}

void set_clock(ViewerControls& c) {
  c.clock_changed = true;
}

// the viewer's own keys; false for any other key
bool viewer_key(int key, const InputContext& ctx, ViewerControls& c) {
  switch (key) {
    case 'p':
      c.paused = !c.paused;
      c.steps = 0;
      set_clock(c);
      return true;
    case 'n':
      if (c.paused) ++c.steps;
      c.paused = true;
      set_clock(c);
      return true;
    case '-':
      c.time_scale = std::max(kMinScale, c.time_scale / 2.0);
      set_clock(c);
      return true;
    case '=':
    case '+':
      c.time_scale = std::min(kMaxScale, c.time_scale * 2.0);
      set_clock(c);
      return true;
    case 'f':
      c.real_time = !c.real_time;
      set_clock(c);
      return true;
    case 'c': next_camera(ctx, c); return true;
    case 'r':
      c.camera = kCameraFollow;
      c.orbit = OrbitCamera{};
      c.view_changed = true;
      return true;
    case '1': return toggle(c.overlays, c);
    case '2': return toggle(c.support.contacts, c);
    case '3': return toggle(c.support.support, c);
    case '4': return toggle(c.support.com, c);
    case 'h': return toggle(c.hud, c);
    case kKeyF12:
    case kKeyPrint: c.screenshot = true; return true;
    case kKeyEscape: c.quit = true; return true;
    default: return false;
  }
}

}  // namespace

InputEvent InputEvent::key_press(int key) {
  InputEvent e;
  e.key = key;
  return e;
}

InputEvent InputEvent::button_press(int button, int x, int y, bool shift) {
  InputEvent e;
  e.type = Type::kButtonPress;
  e.button = button;
  e.x = x;
  e.y = y;
  e.shift = shift;
  return e;
}

InputEvent InputEvent::button_release(int button, int x, int y) {
  InputEvent e = button_press(button, x, y);
  e.type = Type::kButtonRelease;
  return e;
}

InputEvent InputEvent::motion(int x, int y) {
  InputEvent e;
  e.type = Type::kMotion;
  e.x = x;
  e.y = y;
  return e;
}

InputEvent InputEvent::close() {
  InputEvent e;
  e.type = Type::kClose;
  return e;
}

render::CameraView OrbitCamera::view(const Eigen::Vector3d& base) const {
  render::CameraView v;
  v.target = base + centre;
  v.eye = v.target +
          distance * Eigen::Vector3d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  v.fov_y = fov_deg * kDegToRad;
  return v;
}

OrbitCamera OrbitCamera::from_view(const render::CameraView& view, const Eigen::Vector3d& base) {
  OrbitCamera o;
  const Eigen::Vector3d back = view.eye - view.target;
  o.centre = view.target - base;
  o.distance = std::clamp(back.norm(), kMinDistance, kMaxDistance);
  o.yaw = std::atan2(back.y(), back.x());
  o.pitch = std::clamp(std::asin(std::clamp(back.z() / std::max(back.norm(), 1e-9), -1.0, 1.0)), kMinPitch, kMaxPitch);
  o.fov_deg = view.fov_y / kDegToRad;
  return o;
}

const char* camera_slot_name(int slot) {
  switch (slot) {
    case kCameraFollow: return "follow";
    case kCameraFree: return "free";
    case kCameraChase: return "chase";
    case kCameraSide: return "side";
    case kCameraTop: return "top";
    default: return "world";
  }
}

void handle_event(const InputEvent& e, const InputContext& ctx, ViewerControls& c) {
  switch (e.type) {
    case InputEvent::Type::kClose: c.quit = true; return;
    case InputEvent::Type::kKey: {
      if (viewer_key(e.key, ctx, c)) return;
      const char code = ctx.teleop ? teleop_code(e.key) : '\0';
      if (code) c.teleop_keys.push_back(code);
      return;
    }
    case InputEvent::Type::kButtonPress:
      if (e.button == kWheelUp || e.button == kWheelDown) {
        take_orbit(ctx, c);
        zoom(e.button == kWheelUp ? kZoomPerNotch : 1.0 / kZoomPerNotch, c);
        c.view_changed = true;
        return;
      }
      c.drag_button = e.button;
      c.drag_pan = e.button == kButtonMiddle || (e.button == kButtonLeft && e.shift);
      c.last_x = e.x;
      c.last_y = e.y;
      return;
    case InputEvent::Type::kButtonRelease:
      if (e.button == c.drag_button) c.drag_button = 0;
      return;
    case InputEvent::Type::kMotion:
      if (c.drag_button != 0) drag(e, ctx, c);
      return;
  }
}

}  // namespace mobmanip::viewer
