# mobmanip_render: off-screen OpenGL rendering of a scene description; never includes ODE.
# GL contexts: OSMesa (pkg-config osmesa) and / or an EGL surfaceless display (pkg-config egl); at least one.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
find_package(PNG REQUIRED)
if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
  message(FATAL_ERROR "mobmanip_render needs OSMesa (libosmesa6-dev) or EGL (libegl-dev)")
endif()

add_library(mobmanip_render STATIC
  camera.cpp
  draw_passes.cpp
  frame_writer.cpp
  gl_api.cpp
  gl_context.cpp
  heightfield_mesh.cpp
  overlays.cpp
  png_io.cpp
  primitives.cpp
  renderer.cpp
  scene_upload.cpp
  video_writer.cpp)
add_library(mobmanip::render ALIAS mobmanip_render)
target_link_libraries(mobmanip_render PUBLIC mobmanip::mobmanip PRIVATE PNG::PNG)
# each context backend: osmesa_context.cpp / egl_context.cpp when found, else a stub that says why not
foreach(backend osmesa egl)
  string(TOUPPER ${backend} prefix)
  if(${prefix}_FOUND)
    target_sources(mobmanip_render PRIVATE ${backend}_context.cpp)
    target_link_libraries(mobmanip_render PRIVATE PkgConfig::${prefix})
  else()
    target_sources(mobmanip_render PRIVATE ${backend}_context_unavailable.cpp)
  endif()
endforeach()
target_compile_features(mobmanip_render PUBLIC cxx_std_17)
set_target_properties(mobmanip_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
mobmanip_set_warnings(mobmanip_render)
