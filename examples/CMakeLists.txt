# Small programs that show the library in use; each is also run as a test.

# mobmanip_add_example(<name> LIB <target> [LABEL label] [ARGS arg...]): <name>.cpp linked with LIB, run
# (with ARGS) as the test example_<name>, and with --help as example_<name>_help.
function(mobmanip_add_example name)
  cmake_parse_arguments(ARG "" "LIB;LABEL" "ARGS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIB})
  target_compile_definitions(${name} PRIVATE MOBMANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mobmanip_set_warnings(${name})
  if(MOBMANIP_BUILD_TESTS)
    add_test(NAME example_${name} COMMAND ${name} ${ARG_ARGS})
    # every example says how it is used
    add_test(NAME example_${name}_help COMMAND ${name} --help)
    set_tests_properties(example_${name}_help PROPERTIES PASS_REGULAR_EXPRESSION "^usage: ${name}")
    if(ARG_LABEL)
      set_tests_properties(example_${name} example_${name}_help PROPERTIES LABELS ${ARG_LABEL})
    endif()
  endif()
endfunction()

# FK, IK, wheel, ICR and stability results for the paper's robot.
mobmanip_add_example(paper_robot_demo LIB mobmanip::mobmanip)
# The Fig. 12 straight line in kinematics (scripts/experiments/arm_line.py plots its CSV).
mobmanip_add_example(line_experiment LIB mobmanip::mobmanip)
# A user controller plugged into the simulator (needs mobmanip_sim).
if(MOBMANIP_BUILD_SIM)
  mobmanip_add_example(custom_controller LIB mobmanip::sim LABEL sim)
  # Dead-reckoning drift from the simulated encoders and IMU (docs/validation.md, "Dead reckoning"); the
  # test runs one world at one speed (all of them take half a minute: scripts/experiments/dead_reckoning.py)
  mobmanip_add_example(dead_reckoning LIB mobmanip::sim LABEL sim ARGS --speeds 0.4 rocks)
  # The single-wheel soil bench's curves (docs/terramechanics.md).
  mobmanip_add_example(wheel_bench LIB mobmanip::sim LABEL sim)
endif()
