#pragma once
// The selection: the current specimen (row of the specimen list) and its current landmark
// (template index), shared by the table, the landmark list, the 3D view and the actions.
#include <QObject>

namespace ms::gui {

class AnnotationSelection : public QObject {
  Q_OBJECT
public:
  using QObject::QObject;

  int specimen() const { return specimen_; }  // -1: none
  int landmark() const { return landmark_; }  // -1: none
  void setSpecimen(int row);
  void setLandmark(int index);

signals:
  void specimenChanged(int row);
  void landmarkChanged(int index);

private:
  int specimen_ = -1;
  int landmark_ = -1;
};

}  // namespace ms::gui
