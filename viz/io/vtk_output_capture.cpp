#include "viz/io/vtk_output_capture.h"

#include <vtkObjectFactory.h>

namespace ms::viz {

vtkStandardNewMacro(CapturingOutputWindow)

}  // namespace ms::viz
