find_package(GTest REQUIRED)
include(GoogleTest)

# mobmanip_add_test(<name> [LIBS ...] [LABEL label]): <name>.cpp in the current test folder as one
# GoogleTest executable, discovered by ctest under `label` (default: unit). test/sim and test/render use
# it through their one-line wrappers.
function(mobmanip_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "LIBS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE mobmanip::mobmanip GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE MOBMANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mobmanip_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${ARG_LABEL})
endfunction()

# the kinematics library, one file per header
mobmanip_add_test(sincos_test)
mobmanip_add_test(sincos_avx2_test)
mobmanip_add_test(atan2_test)
mobmanip_add_test(rotation_test)
mobmanip_add_test(dh_test)
mobmanip_add_test(joint_chain_test)
mobmanip_add_test(paper_arm_test)
mobmanip_add_test(paper_arm_batch_test)
mobmanip_add_test(ik_test)
mobmanip_add_test(ik_seed_cache_test)
mobmanip_add_test(analytic_ik_test)
mobmanip_add_test(seeded_ik_test)
mobmanip_add_test(cartesian_line_test)
mobmanip_add_test(cartesian_line_search_test)
mobmanip_add_test(no_allocation_test)
mobmanip_add_test(rocker_bogie_test)
mobmanip_add_test(odometry_test)
mobmanip_add_test(pose_filter_test)
mobmanip_add_test(icr_test)
mobmanip_add_test(stability_test)
mobmanip_add_test(terramechanics_test)

# mobmanip_add_packaging_test(<consumer>): packaging_<consumer> installs the build tree to a staging prefix,
# then configures, builds and runs examples/<consumer> against it (cmake/PackagingTest.cmake). The tests
# install from the same build tree (its install manifest), one at a time.
function(mobmanip_add_packaging_test consumer)
  add_test(NAME packaging_${consumer}
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
      -DSTAGE_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging_${consumer} -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
      -DCONSUMER=${consumer} -DWITH_SIM=${MOBMANIP_BUILD_SIM}
      -P ${PROJECT_SOURCE_DIR}/cmake/PackagingTest.cmake)
  set_tests_properties(packaging_${consumer} PROPERTIES LABELS packaging TIMEOUT 600 RESOURCE_LOCK mobmanip_install)
endfunction()
mobmanip_add_packaging_test(consumer)  # the kinematics library
if(MOBMANIP_BUILD_SIM)
  mobmanip_add_packaging_test(sim_consumer)  # the sim and render components
endif()

# scripts/generate_rover.py: the committed URDFs and meshes are its output, its geometry, inertias and checks
add_test(NAME generate_rover COMMAND python3 ${PROJECT_SOURCE_DIR}/test/generate_rover_test.py)
set_tests_properties(generate_rover PROPERTIES LABELS unit TIMEOUT 300)

# the Python package (docs/python.md): each test/python/test_*.py under pytest, in the interpreter that
# scripts/python_env.sh set up with the package built from this tree (scripts/test.sh passes it)
set(MOBMANIP_PYTHON_TEST_INTERPRETER "" CACHE FILEPATH "A Python with the mobmanip package installed: runs test/python")
if(MOBMANIP_PYTHON_TEST_INTERPRETER)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS python_tests)
    get_filename_component(unit ${file} NAME_WE)
    add_test(NAME python_${unit} COMMAND ${MOBMANIP_PYTHON_TEST_INTERPRETER} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(python_${unit} PROPERTIES LABELS python TIMEOUT 900)
    if(TARGET rover_sim)  # the tests compare the package's runs with rover_sim's
      set_tests_properties(python_${unit} PROPERTIES ENVIRONMENT "MOBMANIP_ROVER_SIM=$<TARGET_FILE:rover_sim>")
    endif()
  endforeach()
  # the replay page's load time is measured: not beside other tests on the same cores
  if(TEST python_test_replay_html)
    set_tests_properties(python_test_replay_html PROPERTIES RUN_SERIAL TRUE)
  endif()
  # the example that runs a scripted baseline through every environment
  add_test(NAME python_example_baselines
           COMMAND ${MOBMANIP_PYTHON_TEST_INTERPRETER} ${PROJECT_SOURCE_DIR}/examples/python/baselines.py --episodes 2)
  set_tests_properties(python_example_baselines PROPERTIES LABELS python TIMEOUT 900)
endif()

if(MOBMANIP_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(render)
  add_subdirectory(fuzz)  # the fuzz harnesses' regression replay (and the fuzzers, MOBMANIP_BUILD_FUZZERS)
endif()
