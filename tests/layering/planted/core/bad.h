#include <QString>
#include <vtkPolyData.h>
