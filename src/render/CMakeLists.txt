# mobmanip_render: off-screen OpenGL rendering (OSMesa) of a scene description; never includes ODE.
