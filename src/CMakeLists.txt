# Compiled parts: the simulator library, the renderer and the live viewer (each in its own folder).
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(viewer)
