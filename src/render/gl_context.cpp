// Choosing an off-screen GL backend.
#include "mobmanip/render/gl_context.hpp"

#include <cstdlib>
#include <cstring>

namespace mobmanip::render {

void GlContext::read_framebuffer(int width, int height, std::uint8_t* rgb) {
  using ReadPixelsFn = void (*)(int, int, int, int, unsigned, unsigned, void*);
  using PixelStoreiFn = void (*)(unsigned, int);
  constexpr unsigned kRgba = 0x1908, kUnsignedByte = 0x1401, kPackAlignment = 0x0D05;  // GL enums
  if (read_pixels_ == nullptr) {
    read_pixels_ = get_proc_address("glReadPixels");
    pixel_store_ = get_proc_address("glPixelStorei");
  }
  const auto w = static_cast<std::size_t>(width);
  rgba_.resize(w * static_cast<std::size_t>(height) * 4u);  // no-op after the first frame
  reinterpret_cast<PixelStoreiFn>(pixel_store_)(kPackAlignment, 4);
  reinterpret_cast<ReadPixelsFn>(read_pixels_)(0, 0, width, height, kRgba, kUnsignedByte, rgba_.data());
  for (int y = 0; y < height; ++y) {  // GL's first row is the bottom one
    const std::uint8_t* src = rgba_.data() + static_cast<std::size_t>(height - 1 - y) * w * 4u;
    std::uint8_t* dst = rgb + static_cast<std::size_t>(y) * w * 3u;
    for (std::size_t x = 0; x < w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
}

std::unique_ptr<GlContext> create_offscreen_context(const GlContextOptions& options, std::string* error) {
  GlBackend backend = options.backend;
  if (backend == GlBackend::kAuto) {
    const char* forced = std::getenv("MOBMANIP_GL_BACKEND");
    if (forced != nullptr && std::strcmp(forced, "osmesa") == 0) backend = GlBackend::kOsMesa;
    if (forced != nullptr && std::strcmp(forced, "egl") == 0) backend = GlBackend::kEgl;
  }
  std::string osmesa_error, egl_error;
  if (backend != GlBackend::kEgl) {
    if (auto context = create_osmesa_context(options, &osmesa_error)) return context;
    if (backend == GlBackend::kOsMesa) {
      if (error != nullptr) *error = osmesa_error;
      return nullptr;
    }
  }
  if (auto context = create_egl_context(options, &egl_error)) return context;
  if (error != nullptr) *error = osmesa_error.empty() ? egl_error : osmesa_error + "; " + egl_error;
  return nullptr;
}

}  // namespace mobmanip::render
