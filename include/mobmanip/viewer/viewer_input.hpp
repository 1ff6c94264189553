#pragma once
/// \file
/// \brief The live viewer's controls as a pure function of input events: keys and mouse in, camera moves,
/// clock changes (pause, step, slow motion, pacing), overlay toggles, screenshot requests and teleop keys
/// out. No window is needed: the viewer feeds it what its window reports, a test feeds it what it likes.

#include <Eigen/Core>
#include <string>

#include "mobmanip/render/camera.hpp"
#include "mobmanip/viewer/support_overlays.hpp"

namespace mobmanip::viewer {

/// Keys that are not printable characters; a printable key is its ASCII code.
enum Key : int {
  kKeyNone = 0,
  kKeyEscape = 27,
  kKeyUp = 0x100,
  kKeyDown,
  kKeyLeft,
  kKeyRight,
  kKeyF12,
  kKeyPrint,
};

/// Mouse buttons as X numbers them.
enum Button : int { kButtonLeft = 1, kButtonMiddle = 2, kButtonRight = 3, kWheelUp = 4, kWheelDown = 5 };

/// One thing the window reports.
struct InputEvent {
  enum class Type { kKey, kButtonPress, kButtonRelease, kMotion, kClose };
  Type type = Type::kKey;
  int key = kKeyNone;  ///< kKey: a Key or an ASCII code
  int button = 0;      ///< kButtonPress / kButtonRelease: a Button
  int x = 0, y = 0;    ///< px from the window's top-left corner (mouse events)
  bool shift = false;  ///< shift held (mouse events: shift + left drag pans)

  static InputEvent key_press(int key);
  static InputEvent button_press(int button, int x, int y, bool shift = false);
  static InputEvent button_release(int button, int x, int y);
  static InputEvent motion(int x, int y);
  static InputEvent close();
};

/// \brief A camera that orbits a point: yaw about world z, pitch above the horizontal, distance.
/// In the follow camera `centre` is an offset from the rover's focus; in the free camera, a world point.
struct OrbitCamera {
  Eigen::Vector3d centre{0.0, 0.0, 0.3};  ///< m
  double yaw = -2.4;                      ///< rad, direction from the centre to the eye, from world +x
  double pitch = 0.35;                    ///< rad, elevation of the eye above the centre
  double distance = 4.5;                  ///< m, from the centre to the eye
  double fov_deg = 50.0;

  /// The view when the centre is `base` + centre (base: the focus for follow, zero for free).
  render::CameraView view(const Eigen::Vector3d& base) const;
  /// The orbit that reproduces `view` around `base` (its target becomes the centre).
  static OrbitCamera from_view(const render::CameraView& view, const Eigen::Vector3d& base);
};

/// The cameras, in the order the camera key cycles through them; the world's <camera> elements follow kTop.
enum CameraSlot : int { kCameraFollow = 0, kCameraFree, kCameraChase, kCameraSide, kCameraTop, kCameraWorld };

/// "follow", "free", "chase", "side", "top", or "world" for the world's cameras.
const char* camera_slot_name(int slot);

/// What the viewer shows and how its clock runs; handle_event changes it, the viewer acts on it.
struct ViewerControls {
  // the clock
  bool paused = false;
  int steps = 0;               ///< frames to advance while paused (the step key)
  double time_scale = 1.0;     ///< simulated seconds per wall second when real_time (1/16 .. 8)
  bool real_time = true;       ///< false: as fast as the physics and the drawing go
  bool clock_changed = false;  ///< pause, step, scale or pacing changed: the viewer re-anchors its clock

  // the camera
  int camera = kCameraChase;  ///< a CameraSlot, or kCameraWorld + i for the world's camera i
  OrbitCamera orbit;          ///< the follow and free cameras
  bool view_changed = false;  ///< the view moved: the viewer redraws, even paused

  // the rest
  bool overlays = true;     ///< the mission's overlay lines (the planned ICR arc, the arm's target line)
  bool hud = true;          ///< the heads-up line drawn in the window (it is the window title too)
  SupportOverlays support;  ///< contacts and forces, the support polygon, the centre of mass
  bool screenshot = false;  ///< a screenshot was asked for (the viewer clears it)
  bool quit = false;        ///< the window closed or Escape
  std::string teleop_keys;  ///< bytes for the teleop task (TeleopDevice key codes: arrows are 'A'..'D')

  // a mouse drag in progress
  int drag_button = 0;
  bool drag_pan = false;
  int last_x = 0, last_y = 0;
};

/// What handle_event needs to know about the viewer.
struct InputContext {
  int world_cameras = 0;                            ///< how many <camera> elements the world has
  bool teleop = false;                              ///< a teleop task can read keys: they go to it
  Eigen::Vector3d focus = Eigen::Vector3d::Zero();  ///< m, the rover's focus now
  render::CameraView view;                          ///< the view being shown
};

/// \brief Applies one event to the controls.
///
/// Keys: p pause / resume, n one frame (pauses first), - / = slower / faster (halve / double the time
/// scale), f real time / as fast as possible, c the next camera, r the follow camera reset, 1 the mission's
/// overlay lines, 2 the contacts and their forces, 3 the support polygon, 4 the centre of mass, F12 or
/// Print a screenshot, Escape quit. With a teleop task: w s a d, the arrows, space, i k j l
/// u o and q go to it (docs/simulator.md, Teleoperation). Mouse: left drag orbits, middle drag or shift +
/// left drag pans, right drag or the wheel zooms; a drag in the chase, side or top camera turns it into the
/// follow camera at the same view, in a world camera into the free camera.
void handle_event(const InputEvent& event, const InputContext& context, ViewerControls& controls);

}  // namespace mobmanip::viewer
