#pragma once
// One figure function for every view of a results folder: `morphosphere-cli render` and the GUI's
// export dialog both call renderFigure, so every figure a user publishes comes from one code path.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/progress.h"
#include "core/results/results_folder.h"
#include "viz/render/figure_output.h"
#include "viz/render/scene_view.h"
#include "viz/views/spherical_grid.h"
#include "viz/views/view_pose.h"

namespace ms::viz {

enum class ViewKind { Grid, Texture, Lod, Normal, Tangential, Growth, Morph, Tps, Sphere, Pca };

// Names as `render --view` spells them (inline: the CLI parses them without loading VTK).
inline constexpr std::pair<ViewKind, const char*> kViewKindNames[] = {
    {ViewKind::Grid, "grid"},     {ViewKind::Texture, "texture"},       {ViewKind::Lod, "lod"},
    {ViewKind::Normal, "normal"}, {ViewKind::Tangential, "tangential"}, {ViewKind::Growth, "growth"},
    {ViewKind::Morph, "morph"},   {ViewKind::Tps, "tps"},               {ViewKind::Sphere, "sphere"},
    {ViewKind::Pca, "pca"}};

// "grid", "texture", ...; nullopt for an unknown name.
inline std::optional<ViewKind> viewKindFromName(const std::string& name) {
  for (const auto& [kind, text] : kViewKindNames) {
    if (name == text) return kind;
  }
  return std::nullopt;
}
inline std::string viewKindName(ViewKind kind) {
  for (const auto& [k, text] : kViewKindNames) {
    if (k == kind) return text;
  }
  return "grid";
}
inline std::string viewKindNames() {  // "grid|texture|...|pca"
  std::string out;
  for (const auto& entry : kViewKindNames) out += (out.empty() ? "" : "|") + std::string(entry.second);
  return out;
}

struct FigureSpec {
  ViewKind view = ViewKind::Grid;
  // The surface of grid / texture / lod views: a specimen's remesh, or a group's mean ("all" = grand
  // mean). Neither: the comparison's from-mean when there is one, else the grand mean.
  std::optional<std::string> specimen;
  std::optional<std::string> group;
  double t = 0.5;                                 // morph / tps: 0 = from-mean, 1 = to-mean
  std::optional<CameraPreset> camera;             // default: left (lateral)
  std::pair<int, int> principalComponents{1, 2};  // pca: PC i on x, PC j on y (1-based)
  std::filesystem::path texture;                  // texture: a PNG; empty = the graticule
  double gridSpacingDegrees = 10.0;
  GridFamilies gridFamilies = GridFamilies::Both;  // grid lines: meridians, parallels or both
  ColorMap normalMap = ColorMap::GreenRed;
  ColorMap growthMap = ColorMap::PurpleYellow;
  bool tpsDistanceColoring = false;  // tps: colour by the distance to the target mean
  bool showLandmarks = true;
  bool arrowsOnNormalMap = true;     // normal: tangential arrows on top (the paper's Fig. 6c)
  std::optional<std::pair<std::string, std::string>> poleLandmarks;  // grid pole axis: north, south
};

// Throws InvalidInputError naming what is wrong (unknown specimen or group, t outside [0, 1],
// a PC beyond the components, no comparison for a comparison view) before anything is drawn.
void validateFigureSpec(const ResultsFolder& results, const FigureSpec& spec);

// What every surface view of one folder shares: the canonical pose (from the grand mean and its
// landmarks) and the remesh's sphere image (the icosphere of the sampling level). The GUI builds its
// own shapes (PC shapes, specimens) in the same frame.
struct FolderGeometry {
  Pose pose;
  TriangleMesh sphere;            // icosphere: sphere position of remesh vertex k
  Eigen::Matrix3d sphereToWorld;  // sphere image -> posed world (pose · Kabsch fit)
  Eigen::Matrix3d gridFrame;      // sphere -> grid coordinates
};
FolderGeometry folderGeometry(const ResultsFolder& results, const FigureSpec& spec = {});

// Fills `view` with the figure's scene (surfaces, lines, arrows, landmarks, camera) for a surface
// view (every kind but Pca). The GUI shows it interactively; renderFigure exports it.
void buildFigureScene(SceneView& view, const ResultsFolder& results, const FigureSpec& spec);

class SphericalGridView;

// The morph between the compared means with its grid following (Specht et al. 2007, Fig. 5):
// consistent (1 − t)·from + t·to, or with spec.view == Tps the landmark-only TPS morph
// (1 − t)·from + t·tps, optionally coloured by its distance to the target mean (core's exact
// point-to-triangle distance). setT rewrites the surface, the grid and the landmarks in place.
class MorphView {
public:
  // Throws as validateFigureSpec (e.g. no comparison in the folder).
  MorphView(const ResultsFolder& results, const FigureSpec& spec);
  ~MorphView();
  MorphView(const MorphView&) = delete;
  MorphView& operator=(const MorphView&) = delete;
  void apply(SceneView& view);             // at spec.t, with the figure camera
  void setT(SceneView& view, double t);    // in place
  std::vector<Vec3> positions(double t) const;
  // The layers apply() added (for the GUI's colouring and toggles); nullopt before apply().
  std::optional<SceneView::SurfaceId> surface() const { return surface_; }
  std::optional<SceneView::LayerId> gridLayer() const { return gridLayer_; }

private:
  void setDistanceColoring(SceneView& view, const std::vector<Vec3>& now) const;
  std::vector<LabelledPoint> landmarksAt(double t) const;
  FigureSpec spec_;
  bool tps_ = false;
  TriangleMesh from_, to_;
  std::vector<Vec3> target_;
  std::vector<LabelledPoint> fromLandmarks_, toLandmarks_;
  std::unique_ptr<SphericalGridView> grid_;
  std::optional<SceneView::SurfaceId> surface_;
  std::optional<SceneView::LayerId> gridLayer_;
  double diagonal_ = 0.0;
};

// The pose every figure of the folder uses (canonical pose of the grand mean, view_pose.h).
Pose figurePose(const ResultsFolder& results);

// The posed morph surface at t: Morph (1 − t)·from + t·to, Tps (1 − t)·from + t·tps.
std::vector<Vec3> morphSurfacePositions(const ResultsFolder& results, ViewKind kind, double t);

// The figure as `out` describes (PNG at exactly the size asked, or SVG/PDF/EPS). Atomic: no partial
// file on failure. Throws as validateFigureSpec, FileError when it cannot be written, ms::Error when
// no display is reachable.
void renderFigure(const ResultsFolder& results, const FigureSpec& spec, const FigureOutput& out);

// The paper's figure set (Specht et al. 2007, Figs. 4-6) into `dir` (created; must not exist or be
// empty): pca.png, morph_row.png (t = 0, .25, .5, .75, 1, consistent above TPS), source_grid.png,
// target_grid.png, normal_arrows.png, growth.png and contact_sheet.png. Returns the files written.
// All or nothing: written into a staging folder beside `dir`, renamed when complete.
std::vector<std::filesystem::path> renderPaperFigures(const ResultsFolder& results, const std::filesystem::path& dir,
                                                      int width, int height);

// A morph animation: frame_0000.png ... frame_<N-1>.png (t = k / (N-1)) and morph.ogv (Ogg Theora;
// plus morph.mp4 when ffmpeg is on the PATH) into `dir`, all or nothing as renderPaperFigures.
// `progress` steps once per frame written ("frame k of N", fraction k / N); a cancel throws
// CancelledError at the next frame and leaves neither `dir` nor any partial file.
std::vector<std::filesystem::path> renderMorphFrames(const ResultsFolder& results, const FigureSpec& spec,
                                                     const std::filesystem::path& dir, int frames, int width, int height,
                                                     const Progress& progress = {});

}  // namespace ms::viz
