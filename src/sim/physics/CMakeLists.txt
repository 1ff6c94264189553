# The step pipeline's ODE stages (terrain, rover builder, contacts, actuators, readout): the only folder,
# besides simulation.cpp, that includes ODE. Sources join mobmanip_sim.
target_sources(mobmanip_sim PRIVATE
  actuators.cpp
  contact_merge.cpp
  contacts.cpp
  differential.cpp
  loads.cpp
  ray_cast.cpp
  ray_heightfield.cpp
  readout.cpp
  rover_builder.cpp
  soil.cpp
  terrain_builder.cpp
)
