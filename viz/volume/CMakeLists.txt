# Volume import (NIfTI, MetaImage, TIFF, DICOM) and iso-surface extraction, then preparation.
# Its VTK-free declarations (formats, detection, option/result structs) are ms_viz_volume_types.
add_subdirectory(types)
morphosphere_viz_module(volume DEPENDS ms_viz_io ms_core_prepare ms_viz_volume_types)
