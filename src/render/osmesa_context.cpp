// The OSMesa implementation of GlContext: Mesa's software rasterizer (llvmpipe), no display needed.
#include <GL/osmesa.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "mobmanip/render/gl_context.hpp"

namespace mobmanip::render {
namespace {

using GetStringFn = const GLubyte* (*)(GLenum);

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(OSMesaContext context, int width, int height, bool core)
      : context_(context),
        width_(width),
        height_(height),
        core_(core),
        buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u) {}
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }

  bool make_current() override {
    return OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) == GL_TRUE;
  }

  GlProc get_proc_address(const char* name) const override {
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
  }

  std::string description() const override {
    auto get_string = reinterpret_cast<GetStringFn>(OSMesaGetProcAddress("glGetString"));
    const auto* version = reinterpret_cast<const char*>(get_string(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(get_string(GL_RENDERER));
    return std::string("OSMesa ") + (core_ ? "core " : "legacy ") + (version ? version : "?") + ", " +
           (renderer ? renderer : "?");
  }

  bool is_core_profile() const override { return core_; }

 private:
  OSMesaContext context_;
  int width_, height_;
  bool core_;
  std::vector<unsigned char> buffer_;
};

// "4.5 (Core Profile) Mesa 22.3.6" -> 45
int gl_version_number(const char* version) {
  int major = 0, minor = 0;
  if (version == nullptr || std::sscanf(version, "%d.%d", &major, &minor) != 2) return 0;
  return major * 10 + minor;
}

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context(const GlContextOptions& options, std::string* error) {
  auto fail = [&](const std::string& why) -> std::unique_ptr<GlContext> {
    if (error != nullptr) *error = why;
    return nullptr;
  };
  if (options.width <= 0 || options.height <= 0) return fail("OSMesa: context size must be positive");
  // llvmpipe reads LP_NUM_THREADS when its screen is created; an explicit user setting wins
  const unsigned threads =
      options.threads > 0 ? static_cast<unsigned>(options.threads) : std::max(1u, std::thread::hardware_concurrency());
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);

  OSMesaContext context = nullptr;
  bool core = false;
#if (OSMESA_MAJOR_VERSION * 100 + OSMESA_MINOR_VERSION) >= 1102
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  if (options.core_profile) context = OSMesaCreateContextAttribs(attributes, nullptr);
  core = context != nullptr;
#endif
  if (context == nullptr) context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context == nullptr) return fail("OSMesa: could not create a context (core 3.3 nor legacy)");

  auto result = std::make_unique<OsMesaContext>(context, options.width, options.height, core);
  if (!result->make_current()) return fail("OSMesa: OSMesaMakeCurrent failed");
  auto get_string = reinterpret_cast<GetStringFn>(OSMesaGetProcAddress("glGetString"));
  const char* version = get_string ? reinterpret_cast<const char*>(get_string(GL_VERSION)) : nullptr;
  if (gl_version_number(version) < 33) {
    return fail(std::string("OSMesa: GL 3.3 required, the driver offers ") + (version ? version : "none"));
  }
  return result;
}

}  // namespace mobmanip::render
