# Mission tasks (drive to, turn in place, arm line, arm joints, reach, wait, teleop), one unit each, and
# the sequencer that runs them. Sources join mobmanip_sim.
target_sources(mobmanip_sim PRIVATE
  arm_joints_task.hpp
  arm_line_task.cpp
  drive_to_task.cpp
  motion.cpp
  reach_task.cpp
  task_factory.cpp
  teleop_task.cpp
  turn_in_place_task.cpp
  wait_task.hpp
)
