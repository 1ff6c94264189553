# mobmanip_render: off-screen OpenGL rendering (OSMesa) of a scene description; never includes ODE.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

add_library(mobmanip_render STATIC
  camera.cpp
  frame_writer.cpp
  gl_api.cpp
  heightfield_mesh.cpp
  osmesa_context.cpp
  png_io.cpp
  primitives.cpp
  renderer.cpp
  video_writer.cpp)
add_library(mobmanip::render ALIAS mobmanip_render)
target_link_libraries(mobmanip_render PUBLIC mobmanip::mobmanip PRIVATE PkgConfig::OSMESA PNG::PNG)
target_compile_features(mobmanip_render PUBLIC cxx_std_17)
set_target_properties(mobmanip_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
mobmanip_set_warnings(mobmanip_render)
