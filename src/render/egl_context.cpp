// The EGL implementation of GlContext: a surfaceless Mesa display (EGL_MESA_platform_surfaceless), no
// window system and no OSMesa; the renderer draws into its own framebuffer objects anyway.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "mobmanip/render/gl_context.hpp"

namespace mobmanip::render {
namespace {

using GetStringFn = const unsigned char* (*)(unsigned);
constexpr unsigned kGlVersion = 0x1F02, kGlRenderer = 0x1F01;  // GL enums (no GL header here)

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }

  bool make_current() override {
    return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
  }

  GlProc get_proc_address(const char* name) const override { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); }

  std::string description() const override {
    auto get_string = reinterpret_cast<GetStringFn>(eglGetProcAddress("glGetString"));
    const auto* version = reinterpret_cast<const char*>(get_string(kGlVersion));
    const auto* renderer = reinterpret_cast<const char*>(get_string(kGlRenderer));
    return std::string("EGL surfaceless core ") + (version ? version : "?") + ", " + (renderer ? renderer : "?");
  }

  bool is_core_profile() const override { return true; }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context(const GlContextOptions& options, std::string* error) {
  auto fail = [&](const std::string& why) -> std::unique_ptr<GlContext> {
    if (error != nullptr) *error = why;
    return nullptr;
  };
  const unsigned threads =
      options.threads > 0 ? static_cast<unsigned>(options.threads) : std::max(1u, std::thread::hardware_concurrency());
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);

  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client_extensions == nullptr ||
      std::string(client_extensions).find("EGL_MESA_platform_surfaceless") == std::string::npos) {
    return fail("EGL: EGL_MESA_platform_surfaceless is not available");
  }
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) return fail("EGL: eglGetPlatformDisplayEXT not found");
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || eglInitialize(display, &major, &minor) != EGL_TRUE) {
    return fail("EGL: could not initialise the surfaceless display");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    eglTerminate(display);
    return fail("EGL: desktop OpenGL is not supported");
  }
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,
                                      EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(display, config_attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
    eglTerminate(display);
    return fail("EGL: no RGB8 OpenGL config");
  }
  const EGLint context_attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    return fail("EGL: could not create a GL 3.3 core context");
  }
  auto result = std::make_unique<EglContext>(display, context);
  if (!result->make_current()) return fail("EGL: eglMakeCurrent without a surface failed");
  return result;
}

}  // namespace mobmanip::render
