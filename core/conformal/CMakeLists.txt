# Spherical conformal map (FLASH two-step + refinement + Möbius zero-mass-centre normalization).
morphosphere_core_module(conformal DEPENDS ms_core_mesh ms_core_common morphosphere_cholmod Threads::Threads)
