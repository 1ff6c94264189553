#pragma once
/// \file
/// \brief An off-screen OpenGL context behind a small interface, so the backend can change.
///
/// The renderer needs only three things from a context: to make it current on the calling thread, to look
/// up GL entry points by name, and to read back the bound framebuffer. OSMesa provides all three today;
/// Mesa removed OSMesa in 25.1, and an EGL surfaceless context (EGL_MESA_platform_surfaceless +
/// eglGetProcAddress) can implement this same interface without touching the renderer.

#include <cstdint>
#include <memory>
#include <string>

namespace mobmanip::render {

/// A GL function pointer as returned by a loader (cast to the real signature before calling).
using GlProc = void (*)();

/// Abstract off-screen GL context. Invariant: a context returned by a factory is a GL >= 3.3 context
/// (core profile when the driver offers one) with no default-framebuffer requirements: the renderer draws
/// into its own framebuffer objects.
class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes the context current on the calling thread; false on failure.
  virtual bool make_current() = 0;
  /// The address of a GL function (e.g. "glDrawElements"), or nullptr.
  virtual GlProc get_proc_address(const char* name) const = 0;
  /// \brief Reads the bound read framebuffer as packed RGB8, top row first.
  /// \param[out] rgb width * height * 3 bytes.
  virtual void read_framebuffer(int width, int height, std::uint8_t* rgb) = 0;
  /// Human-readable backend, GL version and renderer, e.g. "OSMesa 4.5 (Core Profile) Mesa 22.3.6, llvmpipe".
  virtual std::string description() const = 0;
  /// True when the context is a core-profile context (false: legacy / compatibility fallback).
  virtual bool is_core_profile() const = 0;

 protected:
  GlContext() = default;
};

/// Options for creating an off-screen context.
struct GlContextOptions {
  int width = 640;    ///< size of the backend's own buffer (px); the renderer uses its own FBOs
  int height = 480;
  /// llvmpipe rasterizer threads (sets LP_NUM_THREADS before the first context when it is unset);
  /// 0 = one per hardware thread.
  int threads = 0;
};

/// \brief Creates an OSMesa context: GL 3.3 core via OSMesaCreateContextAttribs, else a legacy context.
/// \param[out] error Why it failed (when the result is null).
std::unique_ptr<GlContext> create_osmesa_context(const GlContextOptions& options, std::string* error);

}  // namespace mobmanip::render
