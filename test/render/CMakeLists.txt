# Tests of mobmanip_render: one GoogleTest file per header, registered through one helper.

# mobmanip_add_render_test(<name>): test/render/<name>.cpp linked with mobmanip::render.
function(mobmanip_add_render_test name)
  mobmanip_add_test(${name} LIBS mobmanip::render LABEL render)
endfunction()

mobmanip_add_render_test(gl_context_test)
mobmanip_add_render_test(camera_test)
mobmanip_add_render_test(heightfield_mesh_test)
mobmanip_add_render_test(png_io_test)
mobmanip_add_render_test(renderer_test)
mobmanip_add_render_test(frame_writer_test)
mobmanip_add_render_test(replay_writer_test)
mobmanip_add_render_test(render_no_allocation_test)
