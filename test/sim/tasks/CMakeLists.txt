# Unit tests of the mission tasks (src/sim/tasks/), one file per task.
