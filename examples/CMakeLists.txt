# Small programs that show the library in use; each is also run as a test.
add_executable(paper_robot_demo paper_robot_demo.cpp)
target_link_libraries(paper_robot_demo PRIVATE mobmanip::mobmanip)
mobmanip_set_warnings(paper_robot_demo)
if(MOBMANIP_BUILD_TESTS)
  add_test(NAME example_paper_robot_demo COMMAND paper_robot_demo)
endif()
