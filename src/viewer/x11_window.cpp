// The viewer's window: Xlib only. Frames arrive as RGB from the off-screen renderer and are shown with
// XPutImage, which works on any X server (a virtual one included) whatever GL the machine has.

#include "x11_window.hpp"

#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

#include <cstdlib>
#include <cstring>
#include <vector>

namespace mobmanip::viewer::detail {
namespace {

// the lowest set bit of a channel mask, and how many bits it has
void mask_shift(unsigned long mask, int* shift, int* bits) {
  *shift = 0;
  *bits = 0;
  if (mask == 0) return;
  while (!(mask & 1ul)) {
    mask >>= 1;
    ++*shift;
  }
  while (mask & 1ul) {
    mask >>= 1;
    ++*bits;
  }
}

constexpr int kTextMargin = 3;  // px around the heads-up line

int key_of(XKeyEvent& e) {
  char text[8] = {};
  KeySym sym = 0;
  const int n = XLookupString(&e, text, sizeof text, &sym, nullptr);
  switch (sym) {
    case XK_Up: return kKeyUp;
    case XK_Down: return kKeyDown;
    case XK_Left: return kKeyLeft;
    case XK_Right: return kKeyRight;
    case XK_F12: return kKeyF12;
    case XK_Print: return kKeyPrint;
    case XK_Escape: return kKeyEscape;
    default: break;
  }
  if (n == 1 && static_cast<unsigned char>(text[0]) >= 32 && static_cast<unsigned char>(text[0]) < 127) return text[0];
  return kKeyNone;
}

}  // namespace

struct X11Window::Impl {
  Display* display = nullptr;
  Window window = 0;
  GC gc = nullptr;
  XImage* image = nullptr;
  Atom delete_atom = 0;
  int width = 0, height = 0;
  int shift[3] = {}, bits[3] = {};
  std::vector<int> column;       // the source column of each window column
  int ascent = 11, descent = 2;  // px, of the font the heads-up line is drawn in
  std::string text;              // the heads-up line shown over the image

  ~Impl() {
    if (image) XDestroyImage(image);  // frees its pixels (malloc'd below)
    if (gc) XFreeGC(display, gc);
    if (window) XDestroyWindow(display, window);
    if (display) XCloseDisplay(display);
  }

  bool make_image(const Visual* visual, int depth, std::string* error) {
    mask_shift(visual->red_mask, &shift[0], &bits[0]);
    mask_shift(visual->green_mask, &shift[1], &bits[1]);
    mask_shift(visual->blue_mask, &shift[2], &bits[2]);
    auto* pixels = static_cast<char*>(std::calloc(static_cast<std::size_t>(width) * height, 4));
    image = XCreateImage(display, const_cast<Visual*>(visual), static_cast<unsigned>(depth), ZPixmap, 0, pixels,
                         static_cast<unsigned>(width), static_cast<unsigned>(height), 32, 0);
    if (!image || image->bits_per_pixel != 32) {
      if (!image) std::free(pixels);
      *error = "the display's TrueColor visual does not take 32-bit pixels";
      return false;
    }
    return true;
  }

  bool create(const std::string& title, std::string* error) {
    const int screen = DefaultScreen(display);
    XVisualInfo want{};
    want.screen = screen;
    want.c_class = TrueColor;
    int count = 0;
    XVisualInfo* found = XGetVisualInfo(display, VisualScreenMask | VisualClassMask, &want, &count);
    const XVisualInfo* pick = nullptr;
    for (int i = 0; i < count && !pick; ++i)
      if (found[i].depth == 24 || found[i].depth == 32) pick = &found[i];
    if (!pick) {
      if (found) XFree(found);
      *error = "the display has no 24- or 32-bit TrueColor visual";
      return false;
    }
    XSetWindowAttributes attributes{};
    attributes.colormap = XCreateColormap(display, RootWindow(display, screen), pick->visual, AllocNone);
    attributes.background_pixel = 0;
    attributes.border_pixel = 0;
    attributes.event_mask =
        KeyPressMask | ButtonPressMask | ButtonReleaseMask | PointerMotionMask | ExposureMask | StructureNotifyMask;
    window = XCreateWindow(display, RootWindow(display, screen), 0, 0, static_cast<unsigned>(width),
                           static_cast<unsigned>(height), 0, pick->depth, InputOutput, pick->visual,
                           CWColormap | CWBackPixel | CWBorderPixel | CWEventMask, &attributes);
    const bool ok = make_image(pick->visual, pick->depth, error);
    XFree(found);
    if (!ok) return false;
    XSizeHints hints{};  // a fixed size: the renderer draws width x height
    hints.flags = PMinSize | PMaxSize;
    hints.min_width = hints.max_width = width;
    hints.min_height = hints.max_height = height;
    XSetWMNormalHints(display, window, &hints);
    delete_atom = XInternAtom(display, "WM_DELETE_WINDOW", False);
    XSetWMProtocols(display, window, &delete_atom, 1);
    XStoreName(display, window, title.c_str());
    gc = XCreateGC(display, window, 0, nullptr);
    if (XFontStruct* font = XQueryFont(display, XGContextFromGC(gc))) {  // the GC's (the server's default) font
      ascent = font->ascent;
      descent = font->descent;
      XFreeFontInfo(nullptr, font, 1);
    }
    XMapWindow(display, window);
    XFlush(display);
    return true;
  }

  void put() {
    XPutImage(display, window, gc, image, 0, 0, 0, 0, static_cast<unsigned>(width), static_cast<unsigned>(height));
    if (!text.empty()) draw_text();
    XSync(display, False);  // on screen before the run goes on (and before another client reads the window)
  }

  // one line in the server's default font (every X server has one, a virtual one too) on a dark strip
  void draw_text() {
    XSetForeground(display, gc, pixel_of(24, 24, 24));
    XFillRectangle(display, window, gc, 0, 0, static_cast<unsigned>(width),
                   static_cast<unsigned>(ascent + descent + 2 * kTextMargin));
    XSetForeground(display, gc, pixel_of(255, 255, 255));
    XDrawString(display, window, gc, 2 * kTextMargin, kTextMargin + ascent, text.data(), static_cast<int>(text.size()));
  }

  unsigned long pixel_of(unsigned r, unsigned g, unsigned b) const {
    const unsigned rgb[3] = {r, g, b};
    unsigned long pixel = 0;
    for (int c = 0; c < 3; ++c) pixel |= static_cast<unsigned long>(rgb[c] >> (8 - bits[c])) << shift[c];
    return pixel;
  }

  // the image into the window's pixels: each window pixel takes the source pixel under its centre
  void fill(const std::uint8_t* rgb, int src_width, int src_height) {
    auto* out = reinterpret_cast<std::uint32_t*>(image->data);
    column.resize(static_cast<std::size_t>(width));
    for (int x = 0; x < width; ++x) column[static_cast<std::size_t>(x)] = (2 * x + 1) * src_width / (2 * width);
    for (int y = 0; y < height; ++y) {
      const std::uint8_t* row = rgb + static_cast<std::size_t>((2 * y + 1) * src_height / (2 * height)) * src_width * 3;
      std::uint32_t* line = out + static_cast<std::size_t>(y) * width;
      for (int x = 0; x < width; ++x) {
        const std::uint8_t* p = row + 3 * column[static_cast<std::size_t>(x)];
        std::uint32_t pixel = 0;
        for (int c = 0; c < 3; ++c) pixel |= (static_cast<std::uint32_t>(p[c]) >> (8 - bits[c])) << shift[c];
        line[x] = pixel;
      }
    }
  }
};

X11Window::X11Window(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
X11Window::~X11Window() = default;

std::unique_ptr<X11Window> X11Window::open(int width, int height, const std::string& title, std::string* error) {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) {
    *error = "DISPLAY is not set";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->display = XOpenDisplay(name);
  if (!impl->display) {
    *error = std::string("cannot open display '") + name + "'";
    return nullptr;
  }
  impl->width = width;
  impl->height = height;
  if (!impl->create(title, error)) return nullptr;
  return std::unique_ptr<X11Window>(new X11Window(std::move(impl)));
}

void X11Window::present(const std::uint8_t* rgb, int width, int height, const std::string& text) {
  impl_->fill(rgb, width, height);
  impl_->text = text;
  impl_->put();
}

bool X11Window::next_event(InputEvent* out) {
  Impl& w = *impl_;
  while (XPending(w.display) > 0) {
    XEvent e;
    XNextEvent(w.display, &e);
    switch (e.type) {
      case KeyPress: {
        const int key = key_of(e.xkey);
        if (key == kKeyNone) continue;
        *out = InputEvent::key_press(key);
        return true;
      }
      case ButtonPress:
        *out = InputEvent::button_press(static_cast<int>(e.xbutton.button), e.xbutton.x, e.xbutton.y,
                                        (e.xbutton.state & ShiftMask) != 0);
        return true;
      case ButtonRelease:
        *out = InputEvent::button_release(static_cast<int>(e.xbutton.button), e.xbutton.x, e.xbutton.y);
        return true;
      case MotionNotify: *out = InputEvent::motion(e.xmotion.x, e.xmotion.y); return true;
      case ClientMessage:
        if (static_cast<Atom>(e.xclient.data.l[0]) != w.delete_atom) continue;
        *out = InputEvent::close();
        return true;
      case DestroyNotify: *out = InputEvent::close(); return true;
      case Expose:  // uncovered, also while paused: the last image again
        if (e.xexpose.count == 0) w.put();
        continue;
      default: continue;
    }
  }
  return false;
}

void X11Window::set_title(const std::string& title) {
  XStoreName(impl_->display, impl_->window, title.c_str());
  XFlush(impl_->display);
}

unsigned long X11Window::id() const {
  return impl_->window;
}

}  // namespace mobmanip::viewer::detail
