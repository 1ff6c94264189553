# Tests of mobmanip_render: one GoogleTest file per header, registered through one helper.
find_package(GTest REQUIRED)
include(GoogleTest)

# mobmanip_add_render_test(<name>): test/render/<name>.cpp linked with mobmanip::render.
function(mobmanip_add_render_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE mobmanip::render GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MOBMANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mobmanip_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS render)
endfunction()

mobmanip_add_render_test(gl_context_test)
mobmanip_add_render_test(camera_test)
mobmanip_add_render_test(heightfield_mesh_test)
mobmanip_add_render_test(png_io_test)
mobmanip_add_render_test(renderer_test)
mobmanip_add_render_test(frame_writer_test)
mobmanip_add_render_test(render_no_allocation_test)
