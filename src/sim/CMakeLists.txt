# mobmanip_sim: model loading (urdfdom, assimp), worlds (tinyxml2), ODE simulation, controllers, telemetry.
# Its public headers (include/mobmanip/sim/) include none of these libraries: they are all private here
# (the Simulation's pimpl hides ODE). dDOUBLE stays public so that a user who also calls ODE agrees on
# its precision.
# They are found by cmake/mobmanipDependencies.cmake, which the installed package config uses too.
include(${PROJECT_SOURCE_DIR}/cmake/mobmanipDependencies.cmake)
mobmanip_find_dependencies(sim LIBS MOBMANIP_SIM_DEPS MISSING missing)
if(missing)
  list(JOIN missing ", " missing)
  message(FATAL_ERROR "mobmanip_sim needs ${missing} (or configure with -DMOBMANIP_BUILD_SIM=OFF)")
endif()

add_library(mobmanip_sim STATIC)
add_library(mobmanip::sim ALIAS mobmanip_sim)

# sources, one per line
target_sources(mobmanip_sim PRIVATE
  control_loop.cpp
  lidar.cpp
  camera_image_file.cpp
  lidar_scan_file.cpp
  link_tree.cpp
  mesh_import.cpp
  model_loader.cpp
  output_file.cpp
  package_path.cpp
  mission_controller.cpp
  rover_parts.cpp
  run_monitor.cpp
  runner.cpp
  sensors.cpp
  sensor_suite.cpp
  simulation.cpp
  wheel_bench.cpp
  wheel_bench_run.cpp
  telemetry.cpp
  teleop.cpp
  world_parameters.cpp
  world_overrides.cpp
  terrain.cpp
  urdf_index.cpp
  rover_roles.cpp
  world_loader.cpp
  sensors_reader.cpp
  soil_reader.cpp
)
add_subdirectory(physics)
add_subdirectory(tasks)

target_include_directories(mobmanip_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_features(mobmanip_sim PUBLIC cxx_std_17)
target_compile_definitions(mobmanip_sim PUBLIC dDOUBLE)
# ODE, urdfdom, assimp, tinyxml2 and libpng (world heightmaps)
target_link_libraries(mobmanip_sim PUBLIC mobmanip::mobmanip PRIVATE ${MOBMANIP_SIM_DEPS})
set_target_properties(mobmanip_sim PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME sim)
mobmanip_set_warnings(mobmanip_sim)

# package://mobmanip/ paths: the source tree and the install prefix are data folders (package_path.hpp)
include(GNUInstallDirs)
set_source_files_properties(package_path.cpp PROPERTIES COMPILE_DEFINITIONS
  "MOBMANIP_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}\";MOBMANIP_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/mobmanip\"")
