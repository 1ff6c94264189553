# The extension module mobmanip._mobmanip (nanobind) and the package data, installed as the CMake install
# component `python`: scikit-build-core (pyproject.toml) installs only that component into the wheel.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_DIR)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_DIR RESULT_VARIABLE nanobind_found)
  if(NOT nanobind_found EQUAL 0)
    message(FATAL_ERROR "MOBMANIP_BUILD_PYTHON needs nanobind for ${Python_EXECUTABLE} (pip install nanobind)")
  endif()
endif()
find_package(nanobind CONFIG REQUIRED)

# NOMINSIZE: nanobind builds for size (-Os) otherwise, which makes the kinematics kernels 3-7x slower
nanobind_add_module(_mobmanip NB_STATIC NOMINSIZE
  src/module.cpp
  src/errors.cpp
  src/bind_frame.cpp
  src/bind_kinematics.cpp
  src/bind_kinematics_ik.cpp
  src/bind_kinematics_batch.cpp
  src/bind_mobile.cpp
  src/bind_sensors.cpp
  src/bind_sim.cpp
  src/simulator.cpp
  src/bind_render.cpp
)
target_link_libraries(_mobmanip PRIVATE mobmanip::mobmanip mobmanip_sim mobmanip_render)
target_compile_definitions(_mobmanip PRIVATE MOBMANIP_VERSION="${PROJECT_VERSION}")

# the replay page's viewer script, when this build makes it (web/: MOBMANIP_BUILD_WEB_VIEWER with node and
# npm): in the package's data, where run(replay_html=...) looks first
get_property(mobmanip_web_file GLOBAL PROPERTY MOBMANIP_WEB_VIEWER_FILE)
if(mobmanip_web_file)
  add_dependencies(_mobmanip mobmanip_web_viewer)
  target_compile_definitions(_mobmanip PRIVATE MOBMANIP_WEB_VIEWER_BUILD_FILE="${mobmanip_web_file}")
  install(FILES ${mobmanip_web_file} DESTINATION mobmanip/data/web COMPONENT python)
endif()

install(TARGETS _mobmanip LIBRARY DESTINATION mobmanip COMPONENT python)
# the worlds, rovers and meshes inside the package: the module registers the folder (add_data_directory)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/worlds ${PROJECT_SOURCE_DIR}/urdf ${PROJECT_SOURCE_DIR}/meshes
                  ${PROJECT_SOURCE_DIR}/presets
        DESTINATION mobmanip/data COMPONENT python)

# type stubs of the extension, generated from the installed module's signatures and docstrings
nanobind_add_stub(_mobmanip_stub INSTALL_TIME
  MODULE mobmanip._mobmanip
  OUTPUT mobmanip/_mobmanip.pyi
  MARKER_FILE mobmanip/py.typed
  PYTHON_PATH "."
  COMPONENT python
)
