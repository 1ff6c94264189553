// Built instead of egl_context.cpp when EGL was not found at configure time.
#include "mobmanip/render/gl_context.hpp"

namespace mobmanip::render {

std::unique_ptr<GlContext> create_egl_context(const GlContextOptions&, std::string* error) {
  if (error != nullptr) *error = "EGL: mobmanip_render was built without EGL";
  return nullptr;
}

}  // namespace mobmanip::render
