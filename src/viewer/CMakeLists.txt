# mobmanip_viewer: rover_sim --view, the run shown live in an X11 window (the off-screen renderer's frames
# put on screen with XPutImage). Built when Xlib is found (libx11-dev); not part of the installed package.
find_package(X11)
if(NOT X11_FOUND)
  message(STATUS "mobmanip_viewer: Xlib not found (libx11-dev): rover_sim --view is left out")
  return()
endif()
add_library(mobmanip_viewer STATIC live_viewer.cpp support_overlays.cpp viewer_input.cpp x11_window.cpp)
add_library(mobmanip::viewer ALIAS mobmanip_viewer)
target_link_libraries(mobmanip_viewer PUBLIC mobmanip::render mobmanip::sim PRIVATE X11::X11)
target_compile_features(mobmanip_viewer PUBLIC cxx_std_17)
mobmanip_set_warnings(mobmanip_viewer)
