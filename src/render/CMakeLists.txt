# mobmanip_render: off-screen OpenGL rendering of a scene description; never includes ODE.
# GL contexts: OSMesa (pkg-config osmesa) and / or an EGL surfaceless display (pkg-config egl); at least one.
# Found by cmake/mobmanipDependencies.cmake (shared with the installed package config, which then requires
# the backends found here: the global property MOBMANIP_RENDER_GL_BACKENDS).
include(${PROJECT_SOURCE_DIR}/cmake/mobmanipDependencies.cmake)
mobmanip_find_dependencies(render LIBS MOBMANIP_RENDER_DEPS MISSING missing
                           GL_BACKENDS osmesa egl ANY_GL_BACKEND BACKENDS_FOUND backends)
if(missing)
  list(JOIN missing ", " missing)
  message(FATAL_ERROR "mobmanip_render needs ${missing} (or configure with -DMOBMANIP_BUILD_SIM=OFF)")
endif()
set_property(GLOBAL PROPERTY MOBMANIP_RENDER_GL_BACKENDS ${backends})

add_library(mobmanip_render STATIC
  camera.cpp
  draw_passes.cpp
  frame_writer.cpp
  gl_api.cpp
  gl_context.cpp
  gltf_document.cpp
  heightfield_mesh.cpp
  overlays.cpp
  png_io.cpp
  primitives.cpp
  renderer.cpp
  replay_html.cpp
  run_replays.cpp
  replay_writer.cpp
  run_frame_sink.cpp
  scene_upload.cpp
  sensor_camera_renderer.cpp
  video_writer.cpp)
add_library(mobmanip::render ALIAS mobmanip_render)
# libpng and the GL context libraries found
target_link_libraries(mobmanip_render PUBLIC mobmanip::mobmanip PRIVATE ${MOBMANIP_RENDER_DEPS})
# each context backend: osmesa_context.cpp / egl_context.cpp when found, else a stub that says why not
foreach(backend osmesa egl)
  if(backend IN_LIST backends)
    target_sources(mobmanip_render PRIVATE ${backend}_context.cpp)
  else()
    target_sources(mobmanip_render PRIVATE ${backend}_context_unavailable.cpp)
  endif()
endforeach()
target_compile_features(mobmanip_render PUBLIC cxx_std_17)
set_target_properties(mobmanip_render PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME render)
mobmanip_set_warnings(mobmanip_render)
