// Built instead of osmesa_context.cpp when OSMesa was not found at configure time (Mesa >= 25.1).
#include "mobmanip/render/gl_context.hpp"

namespace mobmanip::render {

std::unique_ptr<GlContext> create_osmesa_context(const GlContextOptions&, std::string* error) {
  if (error != nullptr) *error = "OSMesa: mobmanip_render was built without OSMesa";
  return nullptr;
}

}  // namespace mobmanip::render
