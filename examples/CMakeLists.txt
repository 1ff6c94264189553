# Small programs that show the library in use; each is also run as a test.
add_executable(paper_robot_demo paper_robot_demo.cpp)
target_link_libraries(paper_robot_demo PRIVATE mobmanip::mobmanip)
mobmanip_set_warnings(paper_robot_demo)
if(MOBMANIP_BUILD_TESTS)
  add_test(NAME example_paper_robot_demo COMMAND paper_robot_demo)
endif()

# The Fig. 12 straight line in kinematics (scripts/experiments/arm_line.py plots its CSV).
add_executable(line_experiment line_experiment.cpp)
target_link_libraries(line_experiment PRIVATE mobmanip::mobmanip)
mobmanip_set_warnings(line_experiment)
if(MOBMANIP_BUILD_TESTS)
  add_test(NAME example_line_experiment COMMAND line_experiment)
endif()

# A user controller plugged into the simulator (needs mobmanip_sim).
if(MOBMANIP_BUILD_SIM)
  add_executable(custom_controller custom_controller.cpp)
  target_link_libraries(custom_controller PRIVATE mobmanip::sim)
  target_compile_definitions(custom_controller PRIVATE MOBMANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mobmanip_set_warnings(custom_controller)
  if(MOBMANIP_BUILD_TESTS)
    add_test(NAME example_custom_controller COMMAND custom_controller)
    set_tests_properties(example_custom_controller PROPERTIES LABELS sim)
  endif()
endif()
