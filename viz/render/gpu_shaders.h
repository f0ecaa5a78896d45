#pragma once
// Internal to viz/render: the two vertex/fragment shader additions of SceneView, as VTK shader
// replacements on a vtkOpenGLPolyDataMapper's program.
// - Morph: both endpoints of a morph are uploaded once (the points and, for surfaces, the normals as
//   VTK's own attributes, the end shape as extra attributes); the vertex shader draws
//   mix(start, end, t) with the normalized mix of the endpoints' normals. A frame is one uniform.
// - Spherical texture: each vertex carries its sphere direction; the fragment shader computes the
//   grid coordinates q = F·s/|s| and u = φ/2π, v = θ/π per fragment (no per-vertex φ, so no seam
//   band), F a uniform (three rows).
// - Directional lighting: VTK's own shading of camera-fixed directional lights (Lambert diffuse
//   plus Phong specular per light), the same formula with the specular power as a chain of
//   products and the view direction normalized once, instead of one pow() per light and fragment;
//   per fragment, or per vertex for dense closed surfaces.
#include <Eigen/Core>
#include <string>

class vtkActor;
class vtkPolyDataMapper;

namespace ms::viz::detail {

inline constexpr const char* kMorphEndArray = "msMorphEnd";
inline constexpr const char* kMorphEndNormalArray = "msMorphEndNormal";
inline constexpr const char* kSphereDirectionArray = "msSphereDirection";

// Adds the morph to the actor's program (withNormals: the surface is lit and has normals).
void addMorphShader(vtkActor& actor, vtkPolyDataMapper& mapper, bool withNormals);
void setMorphParameter(vtkActor& actor, double t);

// Adds the spherical texture lookup; the actor's texture must be the image stored twice side by
// side (periodicTexture in scene_view.cpp), so bilinear filtering never meets the image edge at φ = 0.
void addSphericalTextureShader(vtkActor& actor, vtkPolyDataMapper& mapper);
void setSphericalFrame(vtkActor& actor, const Eigen::Matrix3d& frame);

// Places the vertices of line ribbons (line_ribbons.h) on screen: each at its own endpoint, moved
// half the width off its segment, perpendicular to the segment's projection. `morph`: the ribbons
// carry a morph's end, drawn at the actor's morph parameter (setMorphParameter).
void addRibbonLineShader(vtkActor& actor, vtkPolyDataMapper& mapper, bool morph);
// The viewport (of the tile being drawn) in pixels and the line width in pixels.
void setRibbonGeometry(vtkActor& actor, int viewportWidth, int viewportHeight, double widthPixels);

// Replaces VTK's fragment lighting of the actor for a renderer lit by exactly `lightCount`
// switched-on directional camera lights (VTK's lighting complexity 2; the light kit's five).
// The actor's specular power is read now: change it only before the first render.
void addDirectionalLightingShader(vtkActor& actor, int lightCount);

// The same lighting evaluated per vertex and interpolated (Gouraud), with the colour still looked up
// per fragment: for a dense surface, where a triangle covers a few pixels, it draws what the
// per-fragment shader draws at a fraction of llvmpipe's cost. Only for a closed surface drawn with
// one side culled (the normal cannot be turned towards the viewer per fragment): the outer side,
// or the inner one if `backFacesShown`.
void addVertexDirectionalLightingShader(vtkActor& actor, int lightCount, bool backFacesShown);

// GLSL statements that set `result` to `base` raised to `power`: a chain of squarings and products
// for an integer power in [1, 256] (exact to float rounding), pow() otherwise.
std::string glslPowerCode(const std::string& result, const std::string& base, double power);

}  // namespace ms::viz::detail
