// morphosphere-cli render: figures of a results folder (docs/visualization.md). The rendering itself
// is in the module libmorphosphere-render.so (VTK + OpenGL), dlopen()ed here only, so the other
// commands never load VTK; the arguments and the results folder are checked before it is loaded.
#include <cstdio>
#include <cstring>
#include <string>

#include "app/cli/cli_module.h"
#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/render_abi.h"
#include "core/common/errors.h"
#include "core/results/results_folder.h"

#ifndef MORPHOSPHERE_RENDER_MODULE_NAME
#error "MORPHOSPHERE_RENDER_MODULE_NAME (the module's file name) is set by app/cli/CMakeLists.txt"
#endif

namespace ms::cli {
namespace {

constexpr const char* kUsage =
    "usage: morphosphere-cli render RESULTS_DIR --view VIEW --out FILE [options]\n"
    "       morphosphere-cli render RESULTS_DIR --figure paper --out DIR [--size WxH]\n"
    "       morphosphere-cli render RESULTS_DIR --view morph|tps --frames N --out DIR [--size WxH]\n"
    "\n"
    "Renders a figure of a results folder written by 'morphosphere-cli run', offscreen.\n"
    "  --view V            grid | texture | lod | normal | tangential | growth | morph | tps | sphere | pca\n"
    "  --out FILE|DIR      .png (exact size), .svg, .pdf or .eps; a new folder for --figure / --frames\n"
    "  --size WxH          pixels (default 1600x1200; 1 to 16384 each side)\n"
    "  --t T               morph/tps: 0 = from-mean, 1 = to-mean (default 0.5)\n"
    "  --specimen ID       grid/texture/lod: a specimen's remesh; sphere: its sphere\n"
    "  --mean GROUP        grid/texture/lod: a group's mean ('all': the grand mean)\n"
    "  --camera PRESET     anterior | posterior | left | right | superior | inferior (default left)\n"
    "  --pcs I,J           pca: PC I on x, PC J on y (default 1,2)\n"
    "  --texture FILE.png  texture: any PNG (default the graticule)\n"
    "  --spacing DEG       grid spacing in degrees (default 10)\n"
    "  --colors paper|cb   normal/growth: the paper's red-green / yellow-purple (default) or colour-blind-safe\n"
    "  --tps-distance      tps: colour by the distance to the target mean\n"
    "  --poles N,S         grid pole axis through two landmarks (north, south)\n"
    "  --no-landmarks      no landmark spheres and labels\n"
    "  --transparent       PNG with a transparent background\n"
    "Needs an X display: run under xvfb-run -a -s \"-screen 0 1920x1080x24\" without one.\n"
    "Exit status: 0 written, 1 rendering failed, 2 bad arguments or input (nothing is written).\n";

std::pair<int, int> parseSize(const std::string& text) {
  const std::size_t x = text.find('x');
  auto side = [&](const std::string& part) {
    std::size_t used = 0;
    long value = -1;
    try {
      value = std::stol(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size()) throw UsageError("--size must be WIDTHxHEIGHT in pixels (e.g. 1600x1200), not '" + text + "'.");
    if (value < 1 || value > viz::kMaxFigureSide) {
      throw UsageError("--size " + text + ": each side must be 1 to " + std::to_string(viz::kMaxFigureSide) + " pixels.");
    }
    return static_cast<int>(value);
  };
  if (x == std::string::npos) throw UsageError("--size must be WIDTHxHEIGHT in pixels (e.g. 1600x1200), not '" + text + "'.");
  return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

std::pair<std::string, std::string> parsePair(const std::string& option, const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 == text.size()) {
    throw UsageError(option + " needs two values separated by a comma, not '" + text + "'.");
  }
  return {text.substr(0, comma), text.substr(comma + 1)};
}

const RenderTable& loadRenderModule() {
  OpenedModule opened = openCliModule(MORPHOSPHERE_RENDER_MODULE_NAME, kRenderEntrySymbol);
  RenderEntry entry = nullptr;
  const RenderTable* table = nullptr;
  if (opened.entry != nullptr) {
    static_assert(sizeof entry == sizeof opened.entry, "a function pointer must fit the address dlsym returns");
    std::memcpy(&entry, &opened.entry, sizeof entry);
    table = entry();
    if (table == nullptr || !sameLayout(*table) || table->render == nullptr || table->unavailableReason == nullptr) {
      closeCliModule(opened, "it was built for another version of morphosphere-cli; rebuild both.");
      table = nullptr;
    }
  }
  if (table == nullptr) {
    throw FileError(opened.path, "rendering needs MorphoSphere's render module, which could not be loaded: " + opened.failure);
  }
  return *table;
}

RenderRequest parseRequest(const Arguments& arguments) {
  if (arguments.positional().size() != 1) throw UsageError("give exactly one results folder.");
  RenderRequest request;
  request.results = arguments.positional().front();
  request.out = arguments.required("--out");
  if (const auto size = arguments.value("--size")) std::tie(request.width, request.height) = parseSize(*size);
  request.transparent = arguments.has("--transparent");
  viz::FigureSpec& spec = request.spec;
  if (const auto figure = arguments.value("--figure")) {
    if (*figure != "paper") throw UsageError("--figure knows only 'paper', not '" + *figure + "'.");
    if (arguments.has("--view")) throw UsageError("give either --figure paper or --view, not both.");
    request.mode = RenderRequest::Mode::PaperSet;
  } else {
    const std::string view = arguments.required("--view");
    const auto kind = viz::viewKindFromName(view);
    if (!kind) throw UsageError("unknown view '" + view + "'; the views are " + viz::viewKindNames() + ".");
    spec.view = *kind;
  }
  if (arguments.has("--frames")) {
    if (spec.view != viz::ViewKind::Morph && spec.view != viz::ViewKind::Tps) throw UsageError("--frames is for --view morph or tps.");
    request.mode = RenderRequest::Mode::MorphFrames;
    request.frames = static_cast<int>(arguments.integer("--frames", 0));
    if (request.frames < 2 || request.frames > 10000) throw UsageError("--frames must be 2 to 10000.");
  }
  spec.t = arguments.number("--t", spec.t);
  if (!(spec.t >= 0.0 && spec.t <= 1.0)) throw UsageError("--t must be in [0, 1] (0 = from-mean, 1 = to-mean), not " + *arguments.value("--t") + ".");
  if (const auto id = arguments.value("--specimen")) spec.specimen = *id;
  if (const auto group = arguments.value("--mean")) spec.group = *group;
  if (spec.specimen && spec.group) throw UsageError("give either --specimen or --mean, not both.");
  if (const auto camera = arguments.value("--camera")) {
    spec.camera = viz::cameraPresetFromName(*camera);
    if (!spec.camera) throw UsageError("unknown camera '" + *camera + "'; use anterior, posterior, left, right, superior or inferior.");
  }
  if (const auto pcs = arguments.value("--pcs")) {
    const auto [i, j] = parsePair("--pcs", *pcs);
    try {
      spec.principalComponents = {std::stoi(i), std::stoi(j)};
    } catch (const std::exception&) {
      throw UsageError("--pcs needs two component numbers like 1,2, not '" + *pcs + "'.");
    }
  }
  if (const auto texture = arguments.value("--texture")) spec.texture = *texture;
  spec.gridSpacingDegrees = arguments.number("--spacing", spec.gridSpacingDegrees);
  if (!(spec.gridSpacingDegrees > 0.0 && spec.gridSpacingDegrees <= 90.0)) throw UsageError("--spacing must be in (0, 90] degrees.");
  if (const auto colors = arguments.value("--colors")) {
    if (*colors == "cb") {
      spec.normalMap = viz::ColorMap::BlueOrange;
      spec.growthMap = viz::ColorMap::CoolWarm;
    } else if (*colors != "paper") {
      throw UsageError("--colors is 'paper' or 'cb', not '" + *colors + "'.");
    }
  }
  spec.tpsDistanceColoring = arguments.has("--tps-distance");
  spec.showLandmarks = !arguments.has("--no-landmarks");
  if (const auto poles = arguments.value("--poles")) spec.poleLandmarks = parsePair("--poles", *poles);
  return request;
}

}  // namespace

int runRender(const Args& args) {
  const Arguments arguments(args, {"--help", "--transparent", "--tps-distance", "--no-landmarks"},
                            {"--view", "--out", "--size", "--t", "--specimen", "--mean", "--camera", "--pcs", "--texture",
                             "--spacing", "--colors", "--poles", "--figure", "--frames"});
  if (arguments.has("--help")) {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  const RenderRequest request = parseRequest(arguments);
  try {
    // Checked here, before VTK is loaded: the folder, the specimen and the group.
    const ResultsFolder results = openResultsFolder(request.results);
    if (request.spec.specimen) remeshPath(results, *request.spec.specimen);
    if (request.spec.group) meanPath(results, *request.spec.group);
    const RenderTable& module = loadRenderModule();
    if (const std::string reason = module.unavailableReason(); !reason.empty()) {
      std::fprintf(stderr,
                   "morphosphere-cli render: no X display for OpenGL (%s).\n"
                   "Run it under xvfb-run:  xvfb-run -a -s \"-screen 0 1920x1080x24\" morphosphere-cli render ...\n"
                   "or start a private server (Xvfb :99 -screen 0 1920x1080x24 &) and set DISPLAY=:99.\n",
                   reason.c_str());
      return kExitFailure;
    }
    for (const auto& file : module.render(request)) std::printf("wrote %s\n", file.string().c_str());
  } catch (const InvalidInputError& e) {
    std::fprintf(stderr, "morphosphere-cli render: error: %s\n", e.what());
    return kExitUsage;
  }
  return kExitOk;
}

}  // namespace ms::cli
