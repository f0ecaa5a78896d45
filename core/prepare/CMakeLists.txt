# Preparing real scans: closing, genus repair, simplification, remeshing, deviation measurement.
morphosphere_core_module(prepare DEPENDS ms_core_topology ms_core_mesh ms_core_common CGAL::CGAL OpenMeshCore OpenMeshTools)
