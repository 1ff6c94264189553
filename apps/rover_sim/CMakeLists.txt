# rover_sim: the command-line simulator (thin: argument parsing and wiring).
