# Compiled parts: the simulator library and the renderer (each in its own folder).
add_subdirectory(sim)
add_subdirectory(render)
