# The viewer script of rover_sim --replay-html (docs/viewer.md): three.js (with its GLTFLoader and
# OrbitControls) and the page's own script (src/) bundled by esbuild into one file, both at the exact
# versions web/package-lock.json pins (npm ci). Needs node and npm when building; without them the viewer
# is left out and rover_sim --replay-html says so.
find_program(MOBMANIP_NODE node)
find_program(MOBMANIP_NPM npm)
if(NOT MOBMANIP_NODE OR NOT MOBMANIP_NPM OR NOT TARGET rover_sim OR NOT TARGET mobmanip_render)
  message(STATUS "mobmanip: no web viewer (rover_sim --replay-html): needs node, npm and the renderer")
  target_compile_definitions(rover_sim PRIVATE MOBMANIP_HAVE_WEB_VIEWER=0)
  return()
endif()

set(web_dir ${PROJECT_BINARY_DIR}/web)
set(bundle ${web_dir}/mobmanip-replay.js)
file(GLOB web_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
add_custom_command(
  OUTPUT ${web_dir}/npm-ci.stamp
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${web_dir}
  COMMAND ${MOBMANIP_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${web_dir}/npm-ci.stamp
  WORKING_DIRECTORY ${web_dir}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci: three.js and esbuild at the versions of web/package-lock.json"
  VERBATIM)
# the sources stay in the source tree; NODE_PATH lets esbuild find the packages in the build tree
add_custom_command(
  OUTPUT ${bundle}
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${web_dir}/node_modules
          ${web_dir}/node_modules/.bin/esbuild ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer.js --bundle --minify
          --format=iife --target=es2020 --legal-comments=eof --log-level=warning --outfile=${bundle}
  DEPENDS ${web_dir}/npm-ci.stamp ${web_sources}
  COMMENT "esbuild: the replay page's viewer script"
  VERBATIM)
add_custom_target(mobmanip_web_viewer ALL DEPENDS ${bundle})
set_property(GLOBAL PROPERTY MOBMANIP_WEB_VIEWER_FILE ${bundle})

# rover_sim reads the script from share/mobmanip/web/ in the data folders, else from this build tree
add_dependencies(rover_sim mobmanip_web_viewer)
target_compile_definitions(rover_sim PRIVATE MOBMANIP_HAVE_WEB_VIEWER=1 MOBMANIP_WEB_VIEWER_BUILD_FILE="${bundle}")
install(FILES ${bundle} DESTINATION ${CMAKE_INSTALL_DATADIR}/mobmanip/web)
