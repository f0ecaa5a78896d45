morphosphere_core_module(io DEPENDS ms_core_mesh)
if(MORPHOSPHERE_FUZZ)
  # Coverage feedback and sanitizers inside the readers themselves (tests/fuzz links them).
  target_compile_options(ms_core_io PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(ms_core_io INTERFACE -fsanitize=address,undefined)
endif()
