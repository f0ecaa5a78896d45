# Volume import (NIfTI, MetaImage, TIFF, DICOM) and iso-surface extraction, then preparation.
morphosphere_viz_module(volume DEPENDS ms_viz_io ms_core_prepare)
