# rover_sim: the command-line simulator (thin: argument parsing and wiring).
add_executable(rover_sim main.cpp)
target_link_libraries(rover_sim PRIVATE mobmanip::sim)
target_compile_definitions(rover_sim PRIVATE MOBMANIP_VERSION="${PROJECT_VERSION}")
# the renderer is optional at build time: without it --frames / --video are refused with a clear error
if(TARGET mobmanip_render)
  target_link_libraries(rover_sim PRIVATE mobmanip::render)
  target_compile_definitions(rover_sim PRIVATE MOBMANIP_HAVE_RENDER=1)
else()
  target_compile_definitions(rover_sim PRIVATE MOBMANIP_HAVE_RENDER=0)
endif()
# the live viewer (--view) when Xlib was found
if(TARGET mobmanip_viewer)
  target_link_libraries(rover_sim PRIVATE mobmanip::viewer)
  target_compile_definitions(rover_sim PRIVATE MOBMANIP_HAVE_VIEWER=1)
endif()
mobmanip_set_warnings(rover_sim)
install(TARGETS rover_sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
