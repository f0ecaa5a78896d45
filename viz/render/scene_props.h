#pragma once
// Internal to viz/render: the scene as data, and the VTK props built from it. A renderer is
// filled from this description, so the on-screen and offscreen renderers show the same scene
// without sharing graphics resources between OpenGL contexts.
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <map>
#include <optional>
#include <vector>

#include "viz/render/scene_view.h"

class vtkLookupTable;
class vtkPolyData;

namespace ms::viz::detail {

struct SurfaceEntry {
  TriangleMesh mesh;  // kept for bounds
  vtkSmartPointer<vtkPolyData> polyData;
  SurfaceStyle style;
  std::optional<ScalarColoring> coloring;
  double rangeMin = 0.0;  // effective scalar range (after defaults and symmetry)
  double rangeMax = 1.0;
  bool visible = true;
};

struct SceneContent {
  std::map<int, SurfaceEntry> surfaces;  // ordered by id: deterministic drawing order
  std::vector<Landmark> landmarks;
  LandmarkStyle landmarkStyle;
  Rgb background{0.32, 0.34, 0.43};
  std::optional<Rgb> backgroundTop;
};

// Throws InvalidInputError when a triangle index is out of range.
vtkSmartPointer<vtkPolyData> polyDataFromMesh(const TriangleMesh& mesh);

// 256 colours sampled from colorMapAt, spanning [minimum, maximum].
vtkSmartPointer<vtkLookupTable> lookupTable(ColorMap map, double minimum, double maximum);

// Bounds of the visible surfaces and the landmarks; nullopt when the scene is empty.
std::optional<BoundingBox> sceneBounds(const SceneContent& content);

// Removes every prop and light of `renderer` and adds those of `content`.
void populateRenderer(vtkRenderer& renderer, const SceneContent& content);

}  // namespace ms::viz::detail
