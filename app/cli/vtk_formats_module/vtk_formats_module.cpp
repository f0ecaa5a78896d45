// libmorphosphere-vtk-formats.so: the VTK-backed readers of morphosphere-cli, loaded by the CLI on
// first use (app/cli/vtk_formats.h). Exports one symbol, the table of app/cli/vtk_formats_abi.h.
#include "app/cli/vtk_formats_abi.h"
#include "viz/io/mesh_loader.h"
#include "viz/volume/volume_surface.h"

namespace {

constexpr ms::cli::VtkFormatsTable makeTable() {
  ms::cli::VtkFormatsTable table = ms::cli::vtkFormatsLayout();
  table.loadMesh = &ms::viz::loadMesh;
  table.prepareVolume = &ms::viz::prepareVolume;
  return table;
}

constexpr ms::cli::VtkFormatsTable kTable = makeTable();

}  // namespace

extern "C" __attribute__((visibility("default"))) const ms::cli::VtkFormatsTable* morphosphere_vtk_formats() {
  return &kTable;
}
