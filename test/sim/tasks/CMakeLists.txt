# Unit tests of the mission tasks (src/sim/tasks/), one file per task, and of what they share (motion).
# mobmanip_add_task_test(<name>): test/sim/tasks/<name>.cpp, which may include the tasks' internal headers
# ("tasks/...") and the simulator tests' helpers.
function(mobmanip_add_task_test name)
  mobmanip_add_sim_test(${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src/sim ${PROJECT_SOURCE_DIR}/test/sim)
endfunction()
mobmanip_add_task_test(wait_task_test)
mobmanip_add_task_test(arm_joints_task_test)
mobmanip_add_task_test(drive_to_task_test)
mobmanip_add_task_test(turn_in_place_task_test)
mobmanip_add_task_test(reach_task_test)
mobmanip_add_task_test(arm_line_task_test)
mobmanip_add_task_test(teleop_task_test)
mobmanip_add_task_test(mission_sequencer_test)
mobmanip_add_task_test(motion_test)
