# Unit tests of the step pipeline's stages (src/sim/physics/), one file per unit.
