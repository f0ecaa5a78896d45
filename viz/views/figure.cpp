#include "viz/views/figure.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>
#include <vtkStdString.h>
#include <vtkTextRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "core/analysis/morph.h"
#include "core/analysis/surface_distance.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "viz/render/png_image.h"
#include "viz/views/pca_chart.h"
#include "viz/views/surface_views.h"

namespace ms::viz {
namespace {

namespace fs = std::filesystem;

bool needsComparison(ViewKind kind) {
  return kind == ViewKind::Normal || kind == ViewKind::Tangential || kind == ViewKind::Growth ||
         kind == ViewKind::Morph || kind == ViewKind::Tps;
}

const Rgb kPaperBackground{1.0, 1.0, 1.0};

}  // namespace

FolderGeometry folderGeometry(const ResultsFolder& results, const FigureSpec& spec) {
  FolderGeometry g;
  const TriangleMesh grand = readMean(results, "all");
  g.pose = canonicalPose(grand.vertices, meanLandmarks(results, "all"), poseOptions(results));
  g.sphere = samplingSphere(results);
  if (g.sphere.vertexCount() != grand.vertexCount()) {
    throw InvalidInputError("The means of '" + results.dir.string() + "' have " + std::to_string(grand.vertexCount()) +
                            " vertices, the level-" + std::to_string(results.samplingLevel) + " icosphere " +
                            std::to_string(g.sphere.vertexCount()) + "; the folder is inconsistent.");
  }
  const Eigen::Matrix3d fit = sphereToSurfaceRotation(g.sphere.vertices, grand.vertices);
  g.sphereToWorld = g.pose.rotation * fit;
  std::optional<std::pair<Vec3, Vec3>> poles;
  if (spec.poleLandmarks) {
    const auto consensus = consensusLandmarks(results);
    auto find = [&](const std::string& name) {
      for (const LabelledPoint& p : consensus) {
        if (p.label == name) return p.position;
      }
      throw InvalidInputError("The pole landmark '" + name + "' is not in the consensus (consensus.csv).");
    };
    poles = std::make_pair(find(spec.poleLandmarks->first), find(spec.poleLandmarks->second));
  }
  g.gridFrame = gridFrame(g.pose, fit, poles);
  return g;
}

namespace {

std::string defaultGroup(const ResultsFolder& results) {
  return results.comparison ? results.comparison->first : std::string("all");
}

// The posed surface and landmarks of the spec's specimen or mean.
struct ChosenSurface {
  TriangleMesh mesh;
  std::vector<LabelledPoint> landmarks;
};

std::vector<LabelledPoint> posed(const Pose& pose, std::vector<LabelledPoint> points) {
  for (LabelledPoint& p : points) p.position = pose.apply(p.position);
  return points;
}

TriangleMesh posed(const Pose& pose, TriangleMesh mesh) {
  mesh.vertices = pose.apply(mesh.vertices);
  return mesh;
}

ChosenSurface chosenSurface(const ResultsFolder& results, const FigureSpec& spec, const Pose& pose) {
  if (spec.specimen) {
    return {posed(pose, readRemesh(results, *spec.specimen)), posed(pose, alignedLandmarks(results, *spec.specimen))};
  }
  const std::string group = spec.group ? *spec.group : defaultGroup(results);
  return {posed(pose, readMean(results, group)), posed(pose, meanLandmarks(results, group))};
}

// Landmarks of a mean are averages that may lie just inside the surface, and on the silhouette the
// engine hides a label whose landmark a ray finds behind the surface: shown half a sphere radius
// out from the centre (the posed origin), they sit on the surface and keep their labels.
void showLiftedLandmarks(SceneView& view, const FigureSpec& spec, std::vector<LabelledPoint> landmarks, double sceneDiagonal) {
  if (!spec.showLandmarks) return;
  for (LabelledPoint& l : landmarks) {
    const double r = l.position.norm();
    if (r > 0.0) l.position *= 1.0 + 0.006 * sceneDiagonal / r;
  }
  showLandmarks(view, landmarks);
}

void finishScene(SceneView& view, const FigureSpec& spec, std::vector<LabelledPoint> landmarks, double sceneDiagonal) {
  showLiftedLandmarks(view, spec, std::move(landmarks), sceneDiagonal);
  view.setBackground(kPaperBackground);
  const CameraDirection camera = cameraDirection(spec.camera.value_or(CameraPreset::Left));
  view.setCameraFitting(camera.direction, camera.up);
  // The fit keeps the whole bounding sphere in view; a braincase is flatter than its sphere, so
  // come 25 % closer (the labels still fit) for a figure that the surface fills.
  CameraPose pose = view.camera();
  pose.position = pose.focalPoint + (pose.position - pose.focalPoint) / 1.25;
  view.setCamera(pose);
}

void requireDisplay() {
  const std::string reason = renderingUnavailableReason();
  if (!reason.empty()) {
    throw Error("Rendering needs an X display: " + reason +
                " Run the command under xvfb-run (xvfb-run -a -s \"-screen 0 1920x1080x24\" morphosphere-cli render ...)"
                " or start a private Xvfb and set DISPLAY.");
  }
}

// A fresh, empty staging folder beside `dir`, renamed onto `dir` by commit(); removed otherwise.
class StagedFolder {
public:
  explicit StagedFolder(const fs::path& dir) : dir_(dir) {
    if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir))) {
      throw InvalidInputError("The output folder '" + dir.string() + "' exists and is not empty; choose a new folder.");
    }
    staging_ = dir.parent_path() / ("." + dir.filename().string() + ".partial");
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
    fs::create_directories(staging_);
  }
  ~StagedFolder() {
    if (!committed_) {
      std::error_code ignored;
      fs::remove_all(staging_, ignored);
    }
  }
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  const fs::path& path() const { return staging_; }
  std::vector<fs::path> commit(const std::vector<std::string>& names) {
    std::error_code ignored;
    fs::remove(dir_, ignored);  // an empty folder given as the target
    fs::rename(staging_, dir_);
    committed_ = true;
    std::vector<fs::path> out;
    for (const std::string& n : names) out.push_back(dir_ / n);
    return out;
  }

private:
  fs::path dir_, staging_;
  bool committed_ = false;
};

FigureOutput pngOutput(const fs::path& path, int width, int height) {
  FigureOutput out;
  out.path = path;
  out.width = width;
  out.height = height;
  out.format = FigureOutput::Format::Png;
  return out;
}

// RGBA tiles pasted into one image (white ground), rows top first.
struct Canvas {
  TextureImage image;
  Canvas(int width, int height) : image{width, height, std::vector<std::uint8_t>(4 * static_cast<std::size_t>(width) * height, 255)} {}
  void paste(const std::vector<std::uint8_t>& rgba, int w, int h, int x0, int y0) {
    for (int y = 0; y < h && y0 + y < image.height; ++y) {
      const int copy = std::min(w, image.width - x0);
      std::memcpy(&image.rgba[4 * (static_cast<std::size_t>(y0 + y) * image.width + x0)],
                  &rgba[4 * static_cast<std::size_t>(y) * w], 4 * static_cast<std::size_t>(copy));
    }
  }
  void pasteImage(const TextureImage& tile, int x0, int y0) { paste(tile.rgba, tile.width, tile.height, x0, y0); }
  // Dark text of font size `pixelHeight` (smaller when wider than maxWidth) with its top-left corner
  // at (x0, y0), blended over the canvas (VTK's FreeType text renderer, the fonts of every other label).
  void text(const std::string& line, int pixelHeight, int maxWidth, int x0, int y0) {
    vtkNew<vtkTextProperty> style;
    style->SetFontFamilyToArial();
    style->SetBold(true);
    style->SetFontSize(pixelHeight);
    style->SetColor(0.08, 0.08, 0.10);
    vtkNew<vtkImageData> rendered;
    int dims[2] = {0, 0};
    vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
    if (renderer == nullptr || !renderer->RenderString(style.Get(), vtkStdString(line), rendered.Get(), dims, 72)) return;
    if (dims[0] > maxWidth && dims[0] > 0) {
      style->SetFontSize(std::max(8, pixelHeight * maxWidth / dims[0]));
      if (!renderer->RenderString(style.Get(), vtkStdString(line), rendered.Get(), dims, 72)) return;
    }
    int extent[6];
    rendered->GetExtent(extent);
    const int w = extent[1] - extent[0] + 1, h = extent[3] - extent[2] + 1;
    const auto* texels = static_cast<const std::uint8_t*>(rendered->GetScalarPointer());
    const int components = rendered->GetNumberOfScalarComponents();
    if (texels == nullptr || components != 4) return;
    // The text's tight box within the (padded) image: the rows and columns with any ink.
    int top = h, bottom = -1, left = w, right = -1;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (texels[4 * (static_cast<std::size_t>(y) * w + x) + 3] == 0) continue;
        top = std::min(top, y), bottom = std::max(bottom, y), left = std::min(left, x), right = std::max(right, x);
      }
    }
    for (int y = top; y <= bottom; ++y) {
      for (int x = left; x <= right; ++x) {
        const int cx = x0 + (x - left), cy = y0 + (bottom - y);  // VTK's rows start at the bottom
        if (cx < 0 || cy < 0 || cx >= image.width || cy >= image.height) continue;
        const std::uint8_t* t = &texels[4 * (static_cast<std::size_t>(y) * w + x)];
        std::uint8_t* d = &image.rgba[4 * (static_cast<std::size_t>(cy) * image.width + cx)];
        const double a = t[3] / 255.0;
        for (int c = 0; c < 3; ++c) d[c] = static_cast<std::uint8_t>(std::lround(a * t[c] + (1.0 - a) * d[c]));
      }
    }
  }
};

// A PNG scaled down by an integer-free box filter to fit (w, h) keeping its aspect ratio.
TextureImage fitted(const TextureImage& source, int w, int h) {
  const double s = std::min(static_cast<double>(w) / source.width, static_cast<double>(h) / source.height);
  const int tw = std::max(1, static_cast<int>(source.width * s)), th = std::max(1, static_cast<int>(source.height * s));
  TextureImage out{tw, th, std::vector<std::uint8_t>(4 * static_cast<std::size_t>(tw) * th)};
  for (int y = 0; y < th; ++y) {
    const int y0 = static_cast<int>(y / s), y1 = std::max(y0 + 1, static_cast<int>((y + 1) / s));
    for (int x = 0; x < tw; ++x) {
      const int x0 = static_cast<int>(x / s), x1 = std::max(x0 + 1, static_cast<int>((x + 1) / s));
      double sum[4] = {0, 0, 0, 0};
      int n = 0;
      for (int yy = y0; yy < std::min(y1, source.height); ++yy) {
        for (int xx = x0; xx < std::min(x1, source.width); ++xx, ++n) {
          for (int c = 0; c < 4; ++c) sum[c] += source.rgba[4 * (static_cast<std::size_t>(yy) * source.width + xx) + c];
        }
      }
      for (int c = 0; c < 4; ++c) {
        out.rgba[4 * (static_cast<std::size_t>(y) * tw + x) + c] = static_cast<std::uint8_t>(n > 0 ? sum[c] / n + 0.5 : 255);
      }
    }
  }
  return out;
}

}  // namespace

void validateFigureSpec(const ResultsFolder& results, const FigureSpec& spec) {
  if (!(spec.t >= 0.0 && spec.t <= 1.0)) {
    throw InvalidInputError("t must be in [0, 1] (0 = from-mean, 1 = to-mean), got " + std::to_string(spec.t) + ".");
  }
  if (spec.specimen && spec.group) throw InvalidInputError("Give either a specimen or a mean group, not both.");
  if (spec.specimen) remeshPath(results, *spec.specimen);
  if (spec.group) meanPath(results, *spec.group);
  if (needsComparison(spec.view) && !results.comparison) {
    throw InvalidInputError("The view '" + viewKindName(spec.view) +
                            "' needs a comparison of two group means, and this results folder has none.");
  }
  if (spec.view == ViewKind::Pca) {
    const PcaTable pca = readPcaTable(results);
    for (int pc : {spec.principalComponents.first, spec.principalComponents.second}) {
      if (pc < 1 || pc > pca.componentCount()) {
        throw InvalidInputError("PC" + std::to_string(pc) + " does not exist: the PCA has " +
                                std::to_string(pca.componentCount()) + " components.");
      }
    }
  }
  if (!(spec.gridSpacingDegrees > 0.0 && spec.gridSpacingDegrees <= 90.0)) {
    throw InvalidInputError("The grid spacing must be in (0, 90] degrees.");
  }
  if (spec.view == ViewKind::Texture && !spec.texture.empty() && !fs::is_regular_file(spec.texture)) {
    throw InvalidInputError("The texture '" + spec.texture.string() + "' does not exist.");
  }
}

// The view objects of a built scene live as long as the SceneView (see MorphScene); for one-shot
// figures they go out of scope after the export, for the GUI the scene's layers stay valid.
void buildFigureScene(SceneView& view, const ResultsFolder& results, const FigureSpec& spec) {
  validateFigureSpec(results, spec);
  if (spec.view == ViewKind::Pca) throw InvalidInputError("The PCA scatter is a chart, not a surface scene (use renderFigure).");
  const FolderGeometry g = folderGeometry(results, spec);
  switch (spec.view) {
    case ViewKind::Grid:
    case ViewKind::Lod:
    case ViewKind::Texture: {
      const ChosenSurface s = chosenSurface(results, spec, g.pose);
      if (spec.view == ViewKind::Texture) {
        TextureView texture(s.mesh, g.sphere.vertices, g.gridFrame,
                            spec.texture.empty() ? graticuleTexture() : readPngImage(spec.texture));
        texture.apply(view);
      } else {
        view.addSurface(s.mesh);
        if (spec.view == ViewKind::Grid) {
          GridViewOptions options;
          options.spacingDegrees = spec.gridSpacingDegrees;
          options.families = spec.gridFamilies;
          SphericalGridView(s.mesh, g.sphere.vertices, g.gridFrame, options).apply(view);
        } else {
          LodWireframeView(s.mesh).apply(view);
        }
      }
      finishScene(view, spec, s.landmarks, boundingBox(s.mesh).diagonal());
      return;
    }
    case ViewKind::Normal:
    case ViewKind::Tangential:
    case ViewKind::Growth: {
      const ComparisonSurface c = readComparison(results);
      // The fields are measured at the from-mean (the reference R), so they are shown on it.
      const TriangleMesh reference = posed(g.pose, readMean(results, c.from));
      const std::vector<Vec3> tangential = g.pose.applyToVectors(c.tangentialDisplacement);
      if (spec.view == ViewKind::Growth) {
        addDivergingField(view, reference, c.logAreaRatio, growthColoring(spec.growthMap));
      } else if (spec.view == ViewKind::Normal) {
        addDivergingField(view, reference, c.normalDisplacement, normalDisplacementColoring(spec.normalMap));
        if (spec.arrowsOnNormalMap) TangentialArrowsView(reference, tangential).apply(view);
      } else {
        view.addSurface(reference);
        TangentialArrowsView(reference, tangential).apply(view);
      }
      finishScene(view, spec, posed(g.pose, meanLandmarks(results, c.from)), boundingBox(reference).diagonal());
      return;
    }
    case ViewKind::Morph:
    case ViewKind::Tps: {
      MorphView(results, spec).apply(view);
      return;
    }
    case ViewKind::Sphere: {
      const std::string id = spec.specimen ? *spec.specimen : results.specimens.at(0).id;
      TriangleMesh sphere = readSpecimenSphere(results, id);
      const std::vector<Vec3> spherePositions = sphere.vertices;
      // Shown turned into the posed frame, so its grid sits as on every surface view.
      for (Vec3& v : sphere.vertices) v = g.sphereToWorld * v;
      view.addSurface(sphere);
      GridViewOptions options;
      options.spacingDegrees = spec.gridSpacingDegrees;
      SphericalGridView(sphere, spherePositions, g.gridFrame, options).apply(view);
      std::vector<LabelledPoint> consensus = consensusLandmarks(results);
      for (LabelledPoint& p : consensus) p.position = g.sphereToWorld * p.position.normalized();
      finishScene(view, spec, consensus, boundingBox(sphere).diagonal());
      return;
    }
    case ViewKind::Pca:
      return;
  }
}

MorphView::MorphView(const ResultsFolder& results, const FigureSpec& spec) : spec_(spec) {
  FigureSpec checked = spec;
  if (checked.view != ViewKind::Tps) checked.view = ViewKind::Morph;
  validateFigureSpec(results, checked);
  tps_ = checked.view == ViewKind::Tps;
  const FolderGeometry g = folderGeometry(results, checked);
  from_ = posed(g.pose, readMean(results, results.comparison->first));
  to_ = posed(g.pose, readMean(results, results.comparison->second));
  target_ = tps_ ? posed(g.pose, readTpsWarp(results)).vertices : to_.vertices;
  fromLandmarks_ = posed(g.pose, meanLandmarks(results, results.comparison->first));
  toLandmarks_ = posed(g.pose, meanLandmarks(results, results.comparison->second));
  GridViewOptions options;
  options.spacingDegrees = spec.gridSpacingDegrees;
  options.families = spec.gridFamilies;
  grid_ = std::make_unique<SphericalGridView>(from_, g.sphere.vertices, g.gridFrame, options);
  diagonal_ = boundingBox(from_).diagonal();
}

MorphView::~MorphView() = default;

std::vector<Vec3> MorphView::positions(double t) const { return morphPositions(from_.vertices, target_, t); }

// Both endpoints (surface and grid) are uploaded once and the vertex shader draws the morph at t
// (SceneView::setSurfaceMorph): a frame is one uniform per layer. The grid at t is the lerp of the
// endpoints' lifted grid points, within the lift (0.15 % of the diagonal) of the grid lifted at t.
void MorphView::apply(SceneView& view) {
  surface_ = view.addSurface(from_);
  view.setSurfaceMorph(*surface_, target_);
  gridLayer_ = grid_->apply(view);
  view.setLineMorph(*gridLayer_, grid_->linePoints(target_));
  view.setSurfaceMorphT(*surface_, spec_.t);
  view.setLineMorphT(*gridLayer_, spec_.t);
  setDistanceColoring(view, positions(spec_.t));
  finishScene(view, spec_, landmarksAt(spec_.t), diagonal_);
}

void MorphView::setT(SceneView& view, double t) {
  if (!surface_) return;
  view.setSurfaceMorphT(*surface_, t);
  view.setLineMorphT(*gridLayer_, t);
  if (tps_ && spec_.tpsDistanceColoring) setDistanceColoring(view, view.surfaceMesh(*surface_).vertices);
  showLiftedLandmarks(view, spec_, landmarksAt(t), diagonal_);
}

void MorphView::setDistanceColoring(SceneView& view, const std::vector<Vec3>& now) const {
  if (!tps_ || !spec_.tpsDistanceColoring) return;
  ScalarColoring coloring;
  coloring.name = "Distance of the TPS morph to the target mean";
  coloring.units = "unit-volume length";
  coloring.values = distancesToSurface(now, to_.vertices, to_.triangles);  // core/analysis, exact point-triangle
  coloring.map = ColorMap::Viridis;
  coloring.minimum = 0.0;
  view.setScalars(*surface_, coloring);
}

// The means' landmarks interpolated like the surface (the TPS is exact at the landmarks).
std::vector<LabelledPoint> MorphView::landmarksAt(double t) const {
  std::vector<LabelledPoint> out = fromLandmarks_;
  for (LabelledPoint& l : out) {
    for (const LabelledPoint& m : toLandmarks_) {
      if (m.label == l.label) l.position = (1.0 - t) * l.position + t * m.position;
    }
  }
  return out;
}

Pose figurePose(const ResultsFolder& results) { return folderGeometry(results, FigureSpec{}).pose; }

std::vector<Vec3> morphSurfacePositions(const ResultsFolder& results, ViewKind kind, double t) {
  FigureSpec spec;
  spec.view = kind;
  spec.t = t;
  return MorphView(results, spec).positions(t);
}

void renderFigure(const ResultsFolder& results, const FigureSpec& spec, const FigureOutput& out) {
  validateFigureSpec(results, spec);
  if (out.width < 1 || out.height < 1 || out.width > kMaxFigureSide || out.height > kMaxFigureSide) {
    throw InvalidInputError("The figure size must be 1 to " + std::to_string(kMaxFigureSide) + " pixels on each side, got " +
                            std::to_string(out.width) + " x " + std::to_string(out.height) + ".");
  }
  requireDisplay();
  if (spec.view == ViewKind::Pca) {
    exportPcaChart(pcaChartFor(results, spec.principalComponents), out);
    return;
  }
  SceneView view;
  view.setViewportSize(out.width, out.height);
  buildFigureScene(view, results, spec);
  view.exportFigure(out);
}

std::vector<fs::path> renderPaperFigures(const ResultsFolder& results, const fs::path& dir, int width, int height) {
  if (!results.comparison) throw InvalidInputError("The paper figure set needs a comparison of two group means; this results folder has none.");
  requireDisplay();
  StagedFolder staged(dir);
  std::vector<std::string> names;
  auto single = [&](const std::string& name, FigureSpec spec) {
    renderFigure(results, spec, pngOutput(staged.path() / name, width, height));
    names.push_back(name);
  };
  exportPcaChart(pcaChartFor(results, {1, 2}), pngOutput(staged.path() / "pca.png", width, height));
  names.push_back("pca.png");
  FigureSpec grid;
  grid.view = ViewKind::Grid;
  grid.group = results.comparison->first;
  single("source_grid.png", grid);
  grid.group = results.comparison->second;
  single("target_grid.png", grid);
  FigureSpec normal;
  normal.view = ViewKind::Normal;
  single("normal_arrows.png", normal);
  FigureSpec growth;
  growth.view = ViewKind::Growth;
  single("growth.png", growth);

  // Morph row (Fig. 5): t = 0, .25, .5, .75, 1, consistent parameterization above, TPS below; each
  // row is one scene whose surface and grid are updated in place, under one camera.
  const int columns = 5, tileW = std::max(4, width / columns), tileH = tileW * 3 / 4;  // 4:3 tiles, as every figure
  Canvas row(tileW * columns, tileH * 2);
  for (int r = 0; r < 2; ++r) {
    SceneView view;
    view.setViewportSize(tileW, tileH);
    FigureSpec spec;
    spec.view = r == 0 ? ViewKind::Morph : ViewKind::Tps;
    spec.t = 0.0;
    spec.showLandmarks = false;
    MorphView morph(results, spec);
    morph.apply(view);
    // Small 4:3 tiles: the fit (which keeps the whole bounding sphere in view) leaves the flat braincase
    // at under half the tile width; 1.9x closer it fills about 85 % of it, uncut.
    const CameraDirection side = cameraDirection(CameraPreset::Left);
    view.setCameraFitting(side.direction, side.up);
    CameraPose pose = view.camera();
    pose.position = pose.focalPoint + (pose.position - pose.focalPoint) / 1.9;
    view.setCamera(pose);
    for (int c = 0; c < columns; ++c) {
      const double t = c / static_cast<double>(columns - 1);
      morph.setT(view, t);
      row.paste(view.renderRgba(tileW, tileH, false), tileW, tileH, c * tileW, r * tileH);
    }
  }
  writeTexturePng(row.image, staged.path() / "morph_row.png");
  names.push_back("morph_row.png");

  // Contact sheet: every figure on a 3 x 2 grid, each under a lettered caption.
  const int sheetW = width, sheetH = height, cellW = sheetW / 3, cellH = sheetH / 2;
  const int captionH = std::max(11, sheetH / 55);
  Canvas sheet(sheetW, sheetH);
  const std::string& from = results.comparison->first;
  const std::string& to = results.comparison->second;
  const std::vector<std::pair<std::string, std::string>> order{
      {"pca.png", "a  PCA: PC1 against PC2"},
      {"source_grid.png", "b  Mean of " + from + " with its grid"},
      {"target_grid.png", "c  Mean of " + to + " with its grid"},
      {"morph_row.png", "d  Morph " + from + " to " + to + ", t = 0 to 1: consistent above, TPS below"},
      {"normal_arrows.png", "e  Normal displacement, tangential arrows"},
      {"growth.png", "f  Local growth log(A / A_ref)"}};
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int x0 = static_cast<int>(i % 3) * cellW, y0 = static_cast<int>(i / 3) * cellH;
    const int imageTop = y0 + captionH * 2;
    const TextureImage tile = fitted(readPngImage(staged.path() / order[i].first), cellW, cellH - captionH * 2);
    sheet.pasteImage(tile, x0 + (cellW - tile.width) / 2, imageTop + (cellH - captionH * 2 - tile.height) / 2);
    sheet.text(order[i].second, captionH, cellW - captionH, x0 + captionH / 2, y0 + captionH / 2);
  }
  writeTexturePng(sheet.image, staged.path() / "contact_sheet.png");
  names.push_back("contact_sheet.png");
  return staged.commit(names);
}

std::vector<fs::path> renderMorphFrames(const ResultsFolder& results, const FigureSpec& spec, const fs::path& dir, int frames,
                                        int width, int height, const Progress& progress) {
  if (frames < 2 || frames > 10000) throw InvalidInputError("The frame count must be 2 to 10000, got " + std::to_string(frames) + ".");
  FigureSpec morph = spec;
  morph.view = spec.view == ViewKind::Tps ? ViewKind::Tps : ViewKind::Morph;
  morph.t = 0.0;
  validateFigureSpec(results, morph);
  if (width < 2 || height < 2 || width > kMaxFigureSide || height > kMaxFigureSide) {
    throw InvalidInputError("The frame size must be 2 to " + std::to_string(kMaxFigureSide) + " pixels on each side.");
  }
  requireDisplay();
  progress.throwIfCancelled();
  StagedFolder staged(dir);
  SceneView view;
  view.setViewportSize(width, height);
  MorphView animation(results, morph);
  animation.apply(view);
  // Theora needs even sizes; the video is cropped by at most one pixel per side.
  const int videoW = width & ~1, videoH = height & ~1;
  vtkNew<vtkImageData> frameImage;
  frameImage->SetDimensions(videoW, videoH, 1);
  frameImage->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  vtkNew<vtkOggTheoraWriter> video;
  const fs::path videoPath = staged.path() / "morph.ogv";
  video->SetFileName(videoPath.string().c_str());
  video->SetInputData(frameImage);
  video->SetRate(std::clamp(frames / 4, 5, 30));
  video->SetQuality(2);
  video->Start();
  std::vector<std::string> names;
  char name[32];
  // A cancel (or a failure) closes the video; the staging folder with every frame is then removed.
  try {
    for (int k = 0; k < frames; ++k) {
      const double t = k / static_cast<double>(frames - 1);
      animation.setT(view, t);
      std::snprintf(name, sizeof name, "frame_%04d.png", k);
      const std::vector<std::uint8_t> rgba = view.renderRgba(width, height, false);
      writeTexturePng(TextureImage{width, height, rgba}, staged.path() / name);
      names.push_back(name);
      auto* dst = static_cast<std::uint8_t*>(frameImage->GetScalarPointer());
      for (int y = 0; y < videoH; ++y) {
        for (int x = 0; x < videoW; ++x) {
          const std::uint8_t* s = &rgba[4 * (static_cast<std::size_t>(videoH - 1 - y) * width + x)];  // VTK: bottom row first
          std::uint8_t* d = dst + 3 * (static_cast<std::size_t>(y) * videoW + x);
          d[0] = s[0];
          d[1] = s[1];
          d[2] = s[2];
        }
      }
      frameImage->Modified();
      video->Write();
      progress.step((k + 1) / static_cast<double>(frames), "frame " + std::to_string(k + 1) + " of " + std::to_string(frames));
    }
  } catch (...) {
    video->End();
    throw;
  }
  video->End();
  if (video->GetError() != 0 || !fs::is_regular_file(videoPath)) throw FileError(videoPath, "the Ogg Theora video could not be written.");
  names.push_back("morph.ogv");
  // MP4 only where Debian's ffmpeg is installed (not a dependency of the program).
  if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
    const std::string command = "ffmpeg -loglevel error -y -framerate " + std::to_string(std::clamp(frames / 4, 5, 30)) + " -i '" +
                                (staged.path() / "frame_%04d.png").string() + "' -pix_fmt yuv420p -vf 'crop=trunc(iw/2)*2:trunc(ih/2)*2' '" +
                                (staged.path() / "morph.mp4").string() + "'";
    if (std::system(command.c_str()) == 0) names.push_back("morph.mp4");
  }
  return staged.commit(names);
}

}  // namespace ms::viz
