// libmorphosphere-render.so: the rendering half of `morphosphere-cli render`, loaded on first use
// (app/cli/render_command.cpp). Exports one symbol, the table of app/cli/render_abi.h.
#include "app/cli/render_abi.h"
#include "core/results/results_folder.h"
#include "viz/render/figure_output.h"
#include "viz/views/figure.h"

namespace {

std::vector<std::filesystem::path> render(const ms::cli::RenderRequest& request) {
  const ms::ResultsFolder results = ms::openResultsFolder(request.results);
  switch (request.mode) {
    case ms::cli::RenderRequest::Mode::PaperSet:
      return ms::viz::renderPaperFigures(results, request.out, request.width, request.height);
    case ms::cli::RenderRequest::Mode::MorphFrames:
      return ms::viz::renderMorphFrames(results, request.spec, request.out, request.frames, request.width, request.height);
    case ms::cli::RenderRequest::Mode::Figure:
      break;
  }
  ms::viz::FigureOutput out;
  out.path = request.out;
  out.width = request.width;
  out.height = request.height;
  out.format = ms::viz::figureFormatFromPath(request.out);
  out.transparentBackground = request.transparent;
  ms::viz::renderFigure(results, request.spec, out);
  return {request.out};
}

std::string unavailableReason() { return ms::viz::renderingUnavailableReason(); }

ms::cli::RenderTable makeTable() {
  ms::cli::RenderTable table = ms::cli::renderLayout();
  table.unavailableReason = &unavailableReason;
  table.render = &render;
  return table;
}

const ms::cli::RenderTable kTable = makeTable();

}  // namespace

extern "C" __attribute__((visibility("default"))) const ms::cli::RenderTable* morphosphere_render() { return &kTable; }
