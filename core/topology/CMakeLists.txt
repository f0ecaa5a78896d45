morphosphere_core_module(topology DEPENDS ms_core_mesh ms_core_common CGAL::CGAL)
