# Mission tasks (drive to, turn in place, arm line, arm joints, reach, wait, teleop), one unit each, and
# the sequencer that runs them. Sources join mobmanip_sim.
