# Tests of mobmanip_render.
