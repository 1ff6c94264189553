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
# the simulator's cameras drawn by the renderer, in a Simulation
mobmanip_add_test(sensor_camera_renderer_test LIBS mobmanip::render mobmanip::sim LABEL render)
# the page of rover_sim --replay-html, and the option itself (with or without the web viewer in this build)
mobmanip_add_render_test(replay_html_test)
if(TARGET rover_sim)
  get_property(web_viewer GLOBAL PROPERTY MOBMANIP_WEB_VIEWER_FILE)
  if(web_viewer)
    set(have_web_viewer 1)
  else()
    set(have_web_viewer 0)
  endif()
  target_compile_definitions(replay_html_test PRIVATE ROVER_SIM_EXE="$<TARGET_FILE:rover_sim>"
                             MOBMANIP_TEST_HAVE_WEB_VIEWER=${have_web_viewer})
  add_dependencies(replay_html_test rover_sim)
endif()

# Optional: -DMOBMANIP_GLTF_VALIDATOR=SCRIPT, a node script over the Khronos glTF validator that exits 0 when the
# .glb it is given has no error (docs/viewer.md), checks replays rover_sim writes of terrain.world (a heightfield)
# and rocks.world (static rocks). Not set by default: the suite never needs node or npm.
if(MOBMANIP_GLTF_VALIDATOR AND TARGET rover_sim)
  find_program(MOBMANIP_NODE node)
  if(NOT MOBMANIP_NODE)
    message(FATAL_ERROR "MOBMANIP_GLTF_VALIDATOR is set but node is not found")
  endif()
  foreach(world terrain rocks)
    set(glb ${CMAKE_CURRENT_BINARY_DIR}/replay_${world}.glb)
    add_test(NAME replay_gltf_validator_${world}
             COMMAND sh -c "\"$1\" --quiet --world $2 --duration 3 --summary /dev/null --replay \"$3\" && \"$4\" \"$5\" \"$3\""
                     sh $<TARGET_FILE:rover_sim> ${world} ${glb} ${MOBMANIP_NODE} ${MOBMANIP_GLTF_VALIDATOR})
    set_tests_properties(replay_gltf_validator_${world} PROPERTIES LABELS render TIMEOUT 300)
  endforeach()
endif()

# the live viewer (rover_sim --view), built when Xlib is found: its controls without a window, then the
# viewer itself and rover_sim --view under a virtual X server that the tests start (skipped without Xvfb)
if(TARGET mobmanip_viewer)
  find_package(X11 REQUIRED)  # the tests send input from a connection of their own
  mobmanip_add_test(viewer_input_test LIBS mobmanip::viewer LABEL render)
  mobmanip_add_test(support_overlays_test LIBS mobmanip::viewer LABEL render)
  mobmanip_add_test(live_viewer_test LIBS mobmanip::viewer X11::X11 LABEL render)
  if(TARGET rover_sim)
    mobmanip_add_test(rover_sim_view_test LIBS X11::X11 LABEL render)
    target_compile_definitions(rover_sim_view_test PRIVATE ROVER_SIM_EXE="$<TARGET_FILE:rover_sim>")
    add_dependencies(rover_sim_view_test rover_sim)
  endif()
endif()
