morphosphere_viz_module(io DEPENDS ms_core_io)
