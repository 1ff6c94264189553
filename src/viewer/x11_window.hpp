#pragma once
// Internal to the viewer: a plain X11 window that shows RGB images (XPutImage) and reports input as
// InputEvents. No GL: the frames come from the off-screen renderer.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mobmanip/viewer/viewer_input.hpp"

namespace mobmanip::viewer::detail {

class X11Window {
 public:
  /// Opens a width x height window on $DISPLAY; null with *error set when there is no display, or no
  /// TrueColor visual of 24 or 32 bits.
  static std::unique_ptr<X11Window> open(int width, int height, const std::string& title, std::string* error);
  ~X11Window();
  X11Window(const X11Window&) = delete;
  X11Window& operator=(const X11Window&) = delete;

  /// Shows a width x height image of packed RGB8 pixels, top row first, scaled to the window (nearest pixel),
  /// with `text` (when not empty) in white on a dark strip along the window's top edge.
  void present(const std::uint8_t* rgb, int width, int height, const std::string& text = {});
  /// The next pending event, false when there is none (never blocks).
  bool next_event(InputEvent* event);
  void set_title(const std::string& title);
  /// The X window id (tests send it events from their own connection).
  unsigned long id() const;

 private:
  struct Impl;
  explicit X11Window(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace mobmanip::viewer::detail
