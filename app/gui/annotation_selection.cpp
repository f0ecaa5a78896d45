#include "app/gui/annotation_selection.h"

namespace ms::gui {

void AnnotationSelection::setSpecimen(int row) {
  if (row == specimen_) return;
  specimen_ = row;
  emit specimenChanged(row);
}

void AnnotationSelection::setLandmark(int index) {
  if (index == landmark_) return;
  landmark_ = index;
  emit landmarkChanged(index);
}

}  // namespace ms::gui
