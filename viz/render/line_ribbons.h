#pragma once
// Internal to viz/render: a line set drawn as ribbons of triangles, two per segment, that the
// vertex shader widens across the screen to the line width in pixels (gpu_shaders.h,
// addRibbonLineShader). Mesa's llvmpipe draws a GL line wider than one pixel one primitive at a
// time on the main thread; the same width as triangles costs a small fraction of that.
//
// Each segment (a, b) gives four vertices: a and b, each twice (one per side), each with its own
// endpoint, the other one and a side of +1 or -1, so the shader can place it half the width off
// the segment.
#include <vtkSmartPointer.h>

#include <array>
#include <vector>

#include "core/mesh/triangle_mesh.h"

class vtkPolyData;

namespace ms::viz::detail {

inline constexpr const char* kRibbonOwnArray = "msOwn";
inline constexpr const char* kRibbonOtherArray = "msOther";
inline constexpr const char* kRibbonSideArray = "msSide";
inline constexpr const char* kRibbonOwnMorphEndArray = "msOwnMorphEnd";
inline constexpr const char* kRibbonOtherMorphEndArray = "msOtherMorphEnd";

struct LineRibbons {
  std::vector<std::array<int, 2>> segments;  // point indices of the line set
  vtkSmartPointer<vtkPolyData> polyData;
};

// The ribbons of the polylines (point indices into `points`, already checked).
LineRibbons makeLineRibbons(const std::vector<std::vector<int>>& polylines, const std::vector<Vec3>& points);

// New positions (of a morph's start): every vertex's own endpoint and the other one.
void writeRibbonPositions(LineRibbons& ribbons, const std::vector<Vec3>& points);

// A GPU morph's end shape, read by the shader beside the start; removed when the morph ends.
void writeRibbonMorphEnd(LineRibbons& ribbons, const std::vector<Vec3>& end);
void removeRibbonMorphEnd(LineRibbons& ribbons);

}  // namespace ms::viz::detail
