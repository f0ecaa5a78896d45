#include "viz/render/gpu_shaders.h"

#include <vtkActor.h>
#include <vtkDataObject.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>
#include <vtkUniforms.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "viz/render/line_ribbons.h"

namespace ms::viz::detail {
namespace {

constexpr const char* kMorphUniform = "msMorphT";
constexpr const char* kFrameRows[3] = {"msFrameRow0", "msFrameRow1", "msFrameRow2"};

// The extra attributes are uploaded as given; VTK's automatic shift and scale of the positions
// would apply to its own points only, so it is switched off for these mappers (scenes here are
// centred near the origin at unit size, where shift and scale are not needed for precision).
void uploadUnshifted(vtkPolyDataMapper& mapper) {
  if (auto* gl = vtkOpenGLPolyDataMapper::SafeDownCast(&mapper)) {
    gl->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  }
}

}  // namespace

void addMorphShader(vtkActor& actor, vtkPolyDataMapper& mapper, bool withNormals) {
  uploadUnshifted(mapper);
  mapper.MapDataArrayToVertexAttribute("msMorphEndMC", kMorphEndArray, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  vtkShaderProperty* shader = actor.GetShaderProperty();
  std::string declarations = "//VTK::PositionVC::Dec\nin vec3 msMorphEndMC;\n";
  if (withNormals) {
    mapper.MapDataArrayToVertexAttribute("msMorphEndNormalMC", kMorphEndNormalArray,
                                         vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
    declarations += "in vec3 msMorphEndNormalMC;\n";
    shader->AddVertexShaderReplacement("//VTK::Normal::Impl", true,
                                       "vec3 msMorphedNormalMC = normalize(mix(normalMC, msMorphEndNormalMC, msMorphT));\n"
                                       "#define normalMC msMorphedNormalMC\n"
                                       "//VTK::Normal::Impl\n",
                                       false);
  }
  shader->AddVertexShaderReplacement("//VTK::PositionVC::Dec", true, declarations, false);
  // VTK's own position code follows (what it contains depends on lighting, picking, ...); from here
  // on it reads the morphed position.
  shader->AddVertexShaderReplacement("//VTK::PositionVC::Impl", true,
                                     "vec4 msMorphedMC = vec4(mix(vertexMC.xyz, msMorphEndMC, msMorphT), 1.0);\n"
                                     "#define vertexMC msMorphedMC\n"
                                     "//VTK::PositionVC::Impl\n",
                                     false);
  setMorphParameter(actor, 0.0);
}

void setMorphParameter(vtkActor& actor, double t) {
  actor.GetShaderProperty()->GetVertexCustomUniforms()->SetUniformf(kMorphUniform, static_cast<float>(t));
}

void addSphericalTextureShader(vtkActor& actor, vtkPolyDataMapper& mapper) {
  uploadUnshifted(mapper);
  mapper.MapDataArrayToVertexAttribute("msSphereMC", kSphereDirectionArray, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  vtkShaderProperty* shader = actor.GetShaderProperty();
  shader->AddVertexShaderReplacement("//VTK::TCoord::Dec", true,
                                     "//VTK::TCoord::Dec\nin vec3 msSphereMC;\nout vec3 msSphereVSOutput;\n", false);
  shader->AddVertexShaderReplacement("//VTK::TCoord::Impl", true, "//VTK::TCoord::Impl\nmsSphereVSOutput = msSphereMC;\n",
                                     false);
  // φ = atan2(q_x, q_z) in [0, 2π), θ = acos(q_y): the grid's convention (spherical_grid.h). The
  // image is stored twice side by side: u < 1/2 reads the second copy, u >= 1/2 the first, so the
  // bilinear neighbours of every u (also across φ = 0) lie inside the texture.
  shader->AddFragmentShaderReplacement("//VTK::TCoord::Dec", true,
                                       "//VTK::TCoord::Dec\n"
                                       "in vec3 msSphereVSOutput;\n"
                                       "vec2 msSphericalUV(vec3 s) {\n"
                                       "  vec3 d = normalize(s);\n"
                                       "  vec3 q = vec3(dot(msFrameRow0, d), dot(msFrameRow1, d), dot(msFrameRow2, d));\n"
                                       "  float u = atan(q.x, q.z) * 0.15915494309;\n"
                                       "  if (u < 0.0) u += 1.0;\n"
                                       "  float v = acos(clamp(q.y, -1.0, 1.0)) * 0.31830988618;\n"
                                       "  return vec2(u < 0.5 ? 0.5 * (u + 1.0) : 0.5 * u, v);\n"
                                       "}\n",
                                       false);
  // VTK's texture lookup reads tcoordVCVSOutput; from here on it reads the per-fragment coordinates.
  shader->AddFragmentShaderReplacement("//VTK::TCoord::Impl", true,
                                       "vec2 msUV = msSphericalUV(msSphereVSOutput);\n"
                                       "#define tcoordVCVSOutput msUV\n"
                                       "//VTK::TCoord::Impl\n",
                                       false);
  setSphericalFrame(actor, Eigen::Matrix3d::Identity());
}

void setSphericalFrame(vtkActor& actor, const Eigen::Matrix3d& frame) {
  vtkUniforms* uniforms = actor.GetShaderProperty()->GetFragmentCustomUniforms();
  for (int row = 0; row < 3; ++row) {
    const float values[3] = {static_cast<float>(frame(row, 0)), static_cast<float>(frame(row, 1)),
                             static_cast<float>(frame(row, 2))};
    uniforms->SetUniform3f(kFrameRows[row], values);
  }
}

void addRibbonLineShader(vtkActor& actor, vtkPolyDataMapper& mapper, bool morph) {
  uploadUnshifted(mapper);  // the endpoints are read in model coordinates, as VTK's points
  const auto point = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  mapper.MapDataArrayToVertexAttribute("msOwnMC", kRibbonOwnArray, point, -1);
  mapper.MapDataArrayToVertexAttribute("msOtherMC", kRibbonOtherArray, point, -1);
  mapper.MapDataArrayToVertexAttribute("msSide", kRibbonSideArray, point, -1);
  std::string declarations = "//VTK::Normal::Dec\nin vec3 msOwnMC;\nin vec3 msOtherMC;\nin float msSide;\n";
  std::string endpoints = "vec3 msOwnNowMC = msOwnMC;\nvec3 msOtherNowMC = msOtherMC;\n";
  if (morph) {
    mapper.MapDataArrayToVertexAttribute("msOwnEndMC", kRibbonOwnMorphEndArray, point, -1);
    mapper.MapDataArrayToVertexAttribute("msOtherEndMC", kRibbonOtherMorphEndArray, point, -1);
    declarations += "in vec3 msOwnEndMC;\nin vec3 msOtherEndMC;\n";
    endpoints =
        "vec3 msOwnNowMC = mix(msOwnMC, msOwnEndMC, msMorphT);\n"
        "vec3 msOtherNowMC = mix(msOtherMC, msOtherEndMC, msMorphT);\n";
    setMorphParameter(actor, 0.0);
  }
  vtkShaderProperty* shader = actor.GetShaderProperty();
  shader->AddVertexShaderReplacement("//VTK::Normal::Dec", true, declarations, false);
  // After VTK's position code: the vertex goes to its own endpoint (at the morph's t) and from
  // there half the width across the segment, in pixels, perpendicular to the direction towards
  // the other endpoint on screen.
  shader->AddVertexShaderReplacement(
      "//VTK::Light::Impl", true,
      endpoints +
          "gl_Position = MCDCMatrix * vec4(msOwnNowMC, 1.0);\n"
          "vec4 msOtherDC = MCDCMatrix * vec4(msOtherNowMC, 1.0);\n"
          "vec2 msAlongPx = (msOtherDC.xy / msOtherDC.w - gl_Position.xy / gl_Position.w) * msViewportPx;\n"
          "float msAlongLength = length(msAlongPx);\n"
          "vec2 msAcross = msAlongLength > 0.0 ? vec2(-msAlongPx.y, msAlongPx.x) / msAlongLength : vec2(0.0);\n"
          "gl_Position.xy += (msSide * msHalfWidthPx * 2.0 * gl_Position.w) * msAcross / msViewportPx;\n"
          "//VTK::Light::Impl\n",
      false);
  setRibbonGeometry(actor, 1, 1, 1.0);
}

void setRibbonGeometry(vtkActor& actor, int viewportWidth, int viewportHeight, double widthPixels) {
  vtkUniforms* uniforms = actor.GetShaderProperty()->GetVertexCustomUniforms();
  const float viewport[2] = {static_cast<float>(std::max(1, viewportWidth)), static_cast<float>(std::max(1, viewportHeight))};
  uniforms->SetUniform2f("msViewportPx", viewport);
  // Never thinner than a pixel: a narrower ribbon would miss pixel centres and break up.
  uniforms->SetUniformf("msHalfWidthPx", static_cast<float>(0.5 * std::max(1.0, widthPixels)));
}

std::string glslPowerCode(const std::string& result, const std::string& base, double power) {
  const bool integer = power >= 1.0 && power <= 256.0 && std::floor(power) == power;
  if (!integer) return "float " + result + " = pow(" + base + ", " + std::to_string(power) + ");\n";
  std::string code = "float " + result + " = 1.0;\nfloat " + result + "Square = " + base + ";\n";
  for (int bits = static_cast<int>(power); bits > 0; bits >>= 1) {
    if (bits & 1) code += result + " *= " + result + "Square;\n";
    if (bits > 1) code += result + "Square *= " + result + "Square;\n";
  }
  return code;
}

namespace {

// The sum over the lights of VTK's complexity-2 terms (vtkOpenGLPolyDataMapper::ReplaceShaderLight):
// Lambert diffuse and Phong specular of each directional camera light, from the unit normal
// `normal` and the unit view direction `view`, both in view coordinates, into `diffuse` and
// `specular` (vec3 variables declared by the caller). VTK's uniforms lightColorI and
// lightDirectionVCI.
std::string lightSumCode(const std::string& normal, const std::string& view, const std::string& diffuse,
                         const std::string& specular, int lightCount, double specularPower) {
  std::string code;
  for (int i = 0; i < lightCount; ++i) {
    const std::string light = std::to_string(i);
    const std::string df = "msDiffuse" + light;
    const std::string sf = "msSpecular" + light;
    code += "float " + df + " = max(0.0, dot(" + normal + ", -lightDirectionVC" + light + "));\n";
    code += diffuse + " += " + df + " * lightColor" + light + ";\n";
    code += "float " + sf + "Base = max(0.0, dot(reflect(lightDirectionVC" + light + ", " + normal + "), " + view + "));\n";
    code += glslPowerCode(sf, sf + "Base", specularPower);
    code += specular + " += sign(" + df + ") * " + sf + " * lightColor" + light + ";\n";
  }
  return code;
}

}  // namespace

void addDirectionalLightingShader(vtkActor& actor, int lightCount) {
  // VTK's normalVCVSOutput here is already normalized and turned towards the viewer.
  std::string code =
      "vec3 diffuse = vec3(0.0);\n"
      "vec3 specular = vec3(0.0);\n"
      "vec3 msViewDirectionVC = normalize(-vertexVC.xyz);\n";
  code += lightSumCode("normalVCVSOutput", "msViewDirectionVC", "diffuse", "specular", lightCount,
                       actor.GetProperty()->GetSpecularPower());
  code +=
      "diffuse = diffuse * diffuseColor;\n"
      "specular = specular * specularColor;\n"
      "gl_FragData[0] = vec4(ambientColor + diffuse + specular, opacity);\n";
  actor.GetShaderProperty()->AddFragmentShaderReplacement("//VTK::Light::Impl", true, code, false);
}

void addVertexDirectionalLightingShader(vtkActor& actor, int lightCount, bool backFacesShown) {
  std::string uniforms;
  for (int i = 0; i < lightCount; ++i) {
    uniforms += "uniform vec3 lightColor" + std::to_string(i) + ";\n";
    uniforms += "uniform vec3 lightDirectionVC" + std::to_string(i) + ";\n";
  }
  vtkShaderProperty* shader = actor.GetShaderProperty();
  shader->AddVertexShaderReplacement("//VTK::Normal::Dec", true,
                                     "//VTK::Normal::Dec\n" + uniforms +
                                         "out vec3 msDiffuseLightVSOutput;\nout vec3 msSpecularLightVSOutput;\n",
                                     false);
  // The last statement of VTK's vertex shader: normalVCVSOutput and vertexVCVSOutput are set (from
  // the morphed shape when the morph is on). Only one side of a culled closed surface is drawn, so
  // the side facing the viewer is known here: the outer one, or the inner one if `backFacesShown`.
  std::string code = std::string("vec3 msNormalVC = ") + (backFacesShown ? "-" : "") +
                     "normalize(normalVCVSOutput);\n"
                     "vec3 msViewDirectionVC = normalize(-vertexVCVSOutput.xyz);\n"
                     "msDiffuseLightVSOutput = vec3(0.0);\n"
                     "msSpecularLightVSOutput = vec3(0.0);\n";
  code += lightSumCode("msNormalVC", "msViewDirectionVC", "msDiffuseLightVSOutput", "msSpecularLightVSOutput", lightCount,
                       actor.GetProperty()->GetSpecularPower());
  shader->AddVertexShaderReplacement("//VTK::Light::Impl", true, code + "//VTK::Light::Impl\n", false);
  shader->AddFragmentShaderReplacement("//VTK::Light::Dec", true,
                                       "//VTK::Light::Dec\nin vec3 msDiffuseLightVSOutput;\nin vec3 msSpecularLightVSOutput;\n",
                                       false);
  shader->AddFragmentShaderReplacement(
      "//VTK::Light::Impl", true,
      "gl_FragData[0] = vec4(ambientColor + msDiffuseLightVSOutput * diffuseColor + msSpecularLightVSOutput * specularColor, opacity);\n",
      false);
}

}  // namespace ms::viz::detail
