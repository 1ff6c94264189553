# Unit tests of the step pipeline's stages (src/sim/physics/), one file per unit. They reach the stages'
# internal headers, and ODE where a stage is checked in a minimal ODE world of its own.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOBMANIP_PHYSICS_TEST_ODE REQUIRED IMPORTED_TARGET ode)

# mobmanip_add_physics_test(<name>): a sim test with src/sim on its include path and ODE linked
function(mobmanip_add_physics_test name)
  mobmanip_add_sim_test(${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
  target_link_libraries(${name} PRIVATE PkgConfig::MOBMANIP_PHYSICS_TEST_ODE)
endfunction()

mobmanip_add_physics_test(terrain_builder_test)
mobmanip_add_physics_test(differential_test)
mobmanip_add_physics_test(contact_merge_test)
mobmanip_add_physics_test(actuators_test)
mobmanip_add_physics_test(readout_test)
mobmanip_add_physics_test(ray_cast_test)
