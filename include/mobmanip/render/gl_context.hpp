#pragma once
/// \file
/// \brief An off-screen OpenGL context behind a small interface, so the backend can change.
///
/// The renderer needs only three things from a context: to make it current on the calling thread, to look
/// up GL entry points by name, and to read back the bound framebuffer. Two implementations: OSMesa
/// (create_osmesa_context) and, because Mesa removed OSMesa in 25.1, an EGL surfaceless display
/// (create_egl_context); the renderer does not know which one it runs on.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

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
  /// \brief Reads the bound read framebuffer as packed RGB8, top row first (same for every backend:
  ///        glReadPixels of RGBA, Mesa's fast path, then alpha dropped and rows flipped).
  /// \param[out] rgb width * height * 3 bytes.
  void read_framebuffer(int width, int height, std::uint8_t* rgb);
  /// Human-readable backend, GL version and renderer, e.g. "OSMesa 4.5 (Core Profile) Mesa 22.3.6, llvmpipe".
  virtual std::string description() const = 0;
  /// True when the context is a core-profile context (false: legacy / compatibility fallback).
  virtual bool is_core_profile() const = 0;

 protected:
  GlContext() = default;

 private:
  std::vector<std::uint8_t> rgba_;  // read-back scratch, sized by the first frame
  GlProc read_pixels_ = nullptr, pixel_store_ = nullptr;
};

/// Which implementation create_offscreen_context uses.
enum class GlBackend {
  kAuto,    ///< MOBMANIP_GL_BACKEND=osmesa|egl if set, else OSMesa, else EGL
  kOsMesa,  ///< Mesa's OSMesa (removed from Mesa in 25.1)
  kEgl,     ///< an EGL surfaceless display (EGL_MESA_platform_surfaceless)
};

/// Options for creating an off-screen context.
struct GlContextOptions {
  GlBackend backend = GlBackend::kAuto;
  bool core_profile = true;  ///< OSMesa: ask for 3.3 core first; false goes straight to the legacy context
  int width = 640;           ///< size of the backend's own buffer (px); the renderer uses its own FBOs
  int height = 480;
  /// llvmpipe rasterizer threads (sets LP_NUM_THREADS before the first context when it is unset);
  /// 0 = one per hardware thread.
  int threads = 0;
};

/// \brief Creates an OSMesa context: GL 3.3 core via OSMesaCreateContextAttribs, else a legacy context.
/// \param[out] error Why it failed (when the result is null).
std::unique_ptr<GlContext> create_osmesa_context(const GlContextOptions& options, std::string* error);

/// \brief Creates a GL 3.3 core context on an EGL surfaceless display (no window system, no OSMesa).
/// \param[out] error Why it failed (when the result is null), e.g. when built without EGL.
std::unique_ptr<GlContext> create_egl_context(const GlContextOptions& options, std::string* error);

/// \brief Creates a context with options.backend (kAuto: MOBMANIP_GL_BACKEND, else OSMesa, then EGL).
/// \param[out] error Every backend's reason when none works.
std::unique_ptr<GlContext> create_offscreen_context(const GlContextOptions& options, std::string* error);

}  // namespace mobmanip::render
