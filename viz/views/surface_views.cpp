#include "viz/views/surface_views.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/mesh/icosphere.h"

namespace ms::viz {
namespace {

constexpr double kPi = 3.14159265358979323846;

double diagonalOf(const std::vector<Vec3>& vertices) {
  TriangleMesh box;
  box.vertices = vertices;
  return boundingBox(box).diagonal();
}

std::vector<Vec3> normalsOf(const std::vector<Triangle>& triangles, const std::vector<Vec3>& vertices) {
  TriangleMesh mesh;
  mesh.vertices = vertices;
  mesh.triangles = triangles;
  return vertexNormals(mesh);
}

void requireSameCount(std::size_t a, std::size_t b, const char* what) {
  if (a != b) {
    throw InvalidInputError(std::string(what) + ": " + std::to_string(b) + " vertex positions for a surface of " +
                            std::to_string(a) + " vertices.");
  }
}

std::vector<Vec2> halvedU(std::vector<Vec2> uv) {
  for (Vec2& c : uv) c.x() *= 0.5;
  return uv;
}

}  // namespace

// ---- spherical grid -----------------------------------------------------------------------------

SphericalGridView::SphericalGridView(const TriangleMesh& surface, const std::vector<Vec3>& spherePositions,
                                     const Eigen::Matrix3d& frame, const GridViewOptions& options)
    : triangles_(surface.triangles), vertices_(surface.vertices), options_(options) {
  requireSameCount(surface.vertices.size(), spherePositions.size(), "Spherical grid");
  SphericalGridOptions grid;
  grid.spacingDegrees = options.spacingDegrees;
  grid.families = options.families;
  grid.frame = frame;
  lines_ = extractSphericalGrid(surface.triangles, spherePositions, grid);
  lift_ = options.liftRelative * diagonalOf(surface.vertices);
}

std::vector<Vec3> SphericalGridView::linePoints(const std::vector<Vec3>& vertices) const {
  return evaluatePolylinePoints(lines_, triangles_, vertices, normalsOf(triangles_, vertices), lift_);
}

SceneView::LayerId SphericalGridView::apply(SceneView& view) {
  LineSet set;
  set.points = linePoints(vertices_);
  for (const auto& line : lines_.polylines) {
    if (line.size() >= 2) set.polylines.push_back(line);
  }
  LineStyle style;
  style.color = options_.color;
  style.width = options_.width;
  layer_ = view.addLines(set, style);
  return *layer_;
}

void SphericalGridView::update(SceneView& view, const std::vector<Vec3>& vertices) {
  requireSameCount(vertices_.size(), vertices.size(), "Spherical grid");
  vertices_ = vertices;
  if (layer_) view.setLinePoints(*layer_, linePoints(vertices_));
}

// ---- level-of-detail wireframe ------------------------------------------------------------------

LodWireframeView::LodWireframeView(const TriangleMesh& remesh, const LodWireframeOptions& options)
    : mesh_(remesh), options_(options) {
  const auto paths = icosphereCoarseEdges(remesh.triangles, options.level);
  std::vector<int> index(remesh.vertices.size(), -1);
  for (const auto& path : paths) {
    std::vector<int> line;
    for (int v : path) {
      if (index[v] < 0) {
        index[v] = static_cast<int>(usedVertices_.size());
        usedVertices_.push_back(v);
      }
      line.push_back(index[v]);
    }
    polylines_.push_back(std::move(line));
  }
  lift_ = options.liftRelative * diagonalOf(remesh.vertices);
}

std::vector<Vec3> LodWireframeView::points(const std::vector<Vec3>& vertices) const {
  const std::vector<Vec3> normals = normalsOf(mesh_.triangles, vertices);
  std::vector<Vec3> out(usedVertices_.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = vertices[usedVertices_[i]] + lift_ * normals[usedVertices_[i]];
  return out;
}

SceneView::LayerId LodWireframeView::apply(SceneView& view) {
  LineStyle style;
  style.color = options_.color;
  style.width = options_.width;
  layer_ = view.addLines(LineSet{points(mesh_.vertices), polylines_}, style);
  return *layer_;
}

void LodWireframeView::update(SceneView& view, const std::vector<Vec3>& vertices) {
  requireSameCount(mesh_.vertices.size(), vertices.size(), "Level-of-detail wireframe");
  mesh_.vertices = vertices;
  if (layer_) view.setLinePoints(*layer_, points(vertices));
}

// ---- textures -----------------------------------------------------------------------------------

TextureImage checkerboardTexture(int width, int height, int squaresAround) {
  TextureImage image{width, height, std::vector<std::uint8_t>(4 * static_cast<std::size_t>(width) * height)};
  const double squares = static_cast<double>(squaresAround);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // Squares of equal angle: squaresAround around the equator, half as many pole to pole.
      const int i = static_cast<int>(std::floor((x + 0.5) / width * squares));
      const int j = static_cast<int>(std::floor((y + 0.5) / height * squares / 2.0));
      const bool dark = ((i + j) % 2) == 0;
      std::uint8_t* p = &image.rgba[4 * (static_cast<std::size_t>(y) * width + x)];
      const std::uint8_t light[3] = {236, 230, 218}, darkColor[3] = {70, 86, 120};
      std::memcpy(p, dark ? darkColor : light, 3);
      p[3] = 255;
    }
  }
  return image;
}

TextureImage graticuleTexture(int width, int height, double spacingDegrees) {
  TextureImage image{width, height, std::vector<std::uint8_t>(4 * static_cast<std::size_t>(width) * height)};
  const double lineHalfWidthDegrees = 0.45;  // about 3 px at 2048 x 1024
  for (int y = 0; y < height; ++y) {
    const double theta = (y + 0.5) / height * 180.0;
    for (int x = 0; x < width; ++x) {
      const double phi = (x + 0.5) / width * 360.0;
      auto near = [&](double value, double halfWidth) {
        const double r = std::fmod(value, spacingDegrees);
        return std::min(r, spacingDegrees - r) < halfWidth;
      };
      // Meridians thin out towards the poles on the sphere; widen them in φ by 1/sin θ to keep
      // them as wide on the surface as the parallels.
      const double sine = std::max(std::sin(theta * kPi / 180.0), 0.05);
      const bool line = near(theta, lineHalfWidthDegrees) || near(phi, lineHalfWidthDegrees / sine);
      const bool primeMeridian = std::min(phi, 360.0 - phi) < 1.2 * lineHalfWidthDegrees / sine;
      const bool equator = std::fabs(theta - 90.0) < 1.2 * lineHalfWidthDegrees;
      std::uint8_t* p = &image.rgba[4 * (static_cast<std::size_t>(y) * width + x)];
      std::uint8_t rgb[3] = {232, 226, 212};                 // paper-like ground
      if (line) rgb[0] = rgb[1] = rgb[2] = 40;                // dark grid lines
      if (primeMeridian || equator) rgb[0] = 170, rgb[1] = 30, rgb[2] = 30;  // reference lines in red
      std::memcpy(p, rgb, 3);
      p[3] = 255;
    }
  }
  return image;
}

void writeTexturePng(const TextureImage& image, const std::filesystem::path& path) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* dst = static_cast<std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(dst + 4 * static_cast<std::size_t>(image.height - 1 - y) * image.width,
                &image.rgba[4 * static_cast<std::size_t>(y) * image.width], 4 * static_cast<std::size_t>(image.width));
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (bytes == nullptr || bytes->GetNumberOfTuples() == 0) throw FileError(path, "the PNG could not be encoded.");
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes->GetPointer(0)), static_cast<std::streamsize>(bytes->GetNumberOfTuples()));
  });
}

TextureView::TextureView(const TriangleMesh& surface, const std::vector<Vec3>& spherePositions, const Eigen::Matrix3d& frame,
                         TextureImage image, const SurfaceStyle& style)
    : split_(splitAtSeam(surface.triangles, spherePositions, frame)), vertices_(surface.vertices), image_(std::move(image)),
      style_(style) {
  requireSameCount(surface.vertices.size(), spherePositions.size(), "Texture");
}

SceneView::SurfaceId TextureView::apply(SceneView& view) {
  TriangleMesh mesh;
  mesh.vertices = splitPositions(split_, vertices_);
  mesh.triangles = split_.triangles;
  surface_ = view.addSurface(mesh, style_);
  view.setTexture(*surface_, periodicInU(image_), halvedU(split_.uv));
  return *surface_;
}

void TextureView::update(SceneView& view, const std::vector<Vec3>& vertices) {
  requireSameCount(vertices_.size(), vertices.size(), "Texture");
  vertices_ = vertices;
  if (surface_) view.setSurfacePositions(*surface_, splitPositions(split_, vertices_));
}

CameraFixedGridView::CameraFixedGridView(const TriangleMesh& surface, const std::vector<Vec3>& spherePositions,
                                         const Eigen::Matrix3d& sphereToWorld, TextureImage image, const SurfaceStyle& style)
    : coordinates_(surface.triangles, spherePositions), triangles_(surface.triangles), vertices_(surface.vertices),
      spherePositions_(spherePositions),
      sphereToWorld_(sphereToWorld), image_(std::move(image)), style_(style) {
  requireSameCount(surface.vertices.size(), spherePositions.size(), "Camera-fixed grid");
}

// The surface is drawn as it is (shared vertices) with its sphere directions as a vertex attribute;
// the fragment shader finds θ, φ in the frame A·F per fragment (SceneView::setSphericalTexture), so a
// new camera rotation is one uniform and the moving seam never smears.
SceneView::SurfaceId CameraFixedGridView::apply(SceneView& view) {
  TriangleMesh mesh;
  mesh.vertices = vertices_;
  mesh.triangles = triangles_;
  surface_ = view.addSurface(mesh, style_);
  view.setSphericalTexture(*surface_, image_, spherePositions_, frameFor(view.cameraRotation()));
  return *surface_;
}

void CameraFixedGridView::update(SceneView& view) {
  if (surface_) view.setSphericalTextureFrame(*surface_, frameFor(view.cameraRotation()));
}

void CameraFixedGridView::updatePositions(SceneView& view, const std::vector<Vec3>& vertices) {
  requireSameCount(vertices_.size(), vertices.size(), "Camera-fixed grid");
  vertices_ = vertices;
  if (surface_) view.setSurfacePositions(*surface_, vertices_);
}

// ---- fields -------------------------------------------------------------------------------------

DivergingFieldOptions normalDisplacementColoring(ColorMap map) {
  return {"Normal displacement (outward > 0)", "unit-volume length", map, std::nullopt};
}

DivergingFieldOptions growthColoring(ColorMap map) {
  return {"Local growth log(A / A_ref)", "", map, std::nullopt};
}

SceneView::SurfaceId addDivergingField(SceneView& view, const TriangleMesh& surface, const std::vector<double>& values,
                                       const DivergingFieldOptions& options, const SurfaceStyle& style) {
  const SceneView::SurfaceId id = view.addSurface(surface, style);
  double m = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) m = std::max(m, std::fabs(v));
  }
  if (options.maxAbs) m = *options.maxAbs;
  if (!(m > 0.0)) m = 1e-12;  // an unchanged surface: every vertex shows the neutral centre colour
  ScalarColoring coloring;
  coloring.name = options.title;
  coloring.units = options.units;
  coloring.values = values;
  coloring.map = options.map;
  coloring.minimum = -m;
  coloring.maximum = m;
  view.setScalars(id, coloring);
  return id;
}

TangentialArrowsView::TangentialArrowsView(const TriangleMesh& surface, const std::vector<Vec3>& tangential,
                                           const TangentialArrowOptions& options)
    : options_(options) {
  requireSameCount(surface.vertices.size(), tangential.size(), "Tangential arrows");
  const int surfaceLevel = icosphereLevelOf(surface.triangles.size());
  const int level = std::clamp(options.sampleLevel, 0, kMaxIcosphereLevel);
  const int wanted = std::min(surface.vertexCount(), icosphereVertexCount(level));
  if (surfaceLevel >= 0 && icosphereVertexCount(surfaceLevel) == surface.vertexCount()) {
    for (int v = 0; v < wanted; ++v) sampled_.push_back(v);  // level-l vertices come first
  } else {
    const int stride = std::max(1, surface.vertexCount() / std::max(1, wanted));
    for (int v = 0; v < surface.vertexCount(); v += stride) sampled_.push_back(v);
  }
  const double diagonal = boundingBox(surface).diagonal();
  double longest = 0.0;
  for (int v : sampled_) longest = std::max(longest, tangential[v].norm());
  scale_ = options.scale ? *options.scale : (longest > 0.0 ? options.longestRelative * diagonal / longest : 1.0);
  const std::vector<Vec3> normals = vertexNormals(surface);
  ArrowStyle probe;
  for (int v : sampled_) {
    const Vec3 vector = tangential[v];
    // Lift by the head radius of this arrow plus the line lift: the glyph sits on the surface.
    const double lift = probe.tipRadiusRelative * scale_ * vector.norm() + kDefaultLiftRelative * diagonal;
    origins_.push_back(surface.vertices[v] + lift * normals[v]);
    vectors_.push_back(vector);
  }
}

SceneView::LayerId TangentialArrowsView::apply(SceneView& view) {
  ArrowStyle style;
  style.color = options_.color;
  style.scale = scale_;
  return view.addArrows(origins_, vectors_, style);
}

void showLandmarks(SceneView& view, const std::vector<LabelledPoint>& landmarks, const LandmarkStyle& style) {
  std::vector<Landmark> list;
  for (const LabelledPoint& l : landmarks) {
    Landmark landmark;
    landmark.label = l.label;
    landmark.position = l.position;
    list.push_back(landmark);
  }
  view.setLandmarks(list, style);
}

}  // namespace ms::viz
