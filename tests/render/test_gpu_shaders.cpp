// The shader paths of SceneView against the CPU paths they replace: a vertex-shader morph at t draws
// what the CPU positions at t draw (same image within the tolerant metric, the silhouette's extreme
// points at their projected pixels, line points where the projection puts them); the CPU positions
// follow t (picking, bounds); back-face culling of closed surfaces keeps every pixel of an
// outward and of an inward oriented sphere; the per-fragment spherical texture puts each texel
// where the sphere direction's (θ, φ) in the frame says, and a new frame moves it; the lit
// surfaces' light-kit shader draws what VTK's own lighting code draws.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataNormals.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"
#include "tests/render/image_compare.h"
#include "tests/render/require_display.h"
#include "viz/render/gpu_shaders.h"
#include "viz/render/scene_view.h"
#include "viz/render/x_display.h"

namespace {

using ms::Vec2;
using ms::Vec3;
using namespace ms::viz;
constexpr double kPi = 3.14159265358979323846;

const Rgb kWhite{1, 1, 1};

SurfaceStyle flatRed() {
  SurfaceStyle style;
  style.lit = false;
  style.color = {0.8, 0.1, 0.1};
  return style;
}

std::vector<Vec3> stretched(const std::vector<Vec3>& points, const Vec3& factors, const Vec3& shift = Vec3::Zero()) {
  std::vector<Vec3> out = points;
  for (Vec3& p : out) p = p.cwiseProduct(factors) + shift;
  return out;
}

std::vector<Vec3> lerp(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double t) {
  std::vector<Vec3> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = (1 - t) * a[i] + t * b[i];
  return out;
}

// Two meridian-like polylines just outside the unit sphere.
LineSet twoLines() {
  LineSet lines;
  for (int k = 0; k < 2; ++k) {
    lines.polylines.emplace_back();
    for (int s = 0; s <= 40; ++s) {
      const double theta = kPi * s / 40, phi = k * kPi / 2 + 0.3;
      lines.polylines.back().push_back(static_cast<int>(lines.points.size()));
      lines.points.push_back(1.01 * Vec3(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)));
    }
  }
  return lines;
}

void placeCamera(SceneView& view) {
  CameraPose pose;
  pose.position = Vec3(0.4, 0.3, 6.0);
  pose.focalPoint = Vec3(0.1, 0, 0);
  pose.viewUp = Vec3(0, 1, 0);
  view.setCamera(pose);
  view.setBackground(kWhite);
}

bool isBackground(const RgbImage& image, int x, int y) {
  const auto c = image.at(x, y);
  return c[0] > 245 && c[1] > 245 && c[2] > 245;
}

TEST(GpuMorph, DrawsWhatTheCpuPositionsDraw) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh sphere = ms::makeIcosphere(4);
  const std::vector<Vec3> end = stretched(sphere.vertices, Vec3(1.5, 0.7, 1.0), Vec3(0.3, 0, 0));
  const LineSet lines = twoLines();
  const std::vector<Vec3> linesEnd = stretched(lines.points, Vec3(1.5, 0.7, 1.0), Vec3(0.3, 0, 0));
  for (double t : {0.3, 0.8}) {
    SceneView gpu;
    gpu.setViewportSize(320, 240);
    const auto surface = gpu.addSurface(sphere, flatRed());
    const auto layer = gpu.addLines(lines);
    gpu.setSurfaceMorph(surface, end);
    gpu.setLineMorph(layer, linesEnd);
    gpu.setSurfaceMorphT(surface, t);
    gpu.setLineMorphT(layer, t);
    placeCamera(gpu);
    const RgbImage shader = gpu.renderImage(320, 240);

    ms::TriangleMesh now = sphere;
    now.vertices = lerp(sphere.vertices, end, t);
    SceneView cpu;
    cpu.setViewportSize(320, 240);
    cpu.addSurface(now, flatRed());
    LineSet linesNow = lines;
    linesNow.points = lerp(lines.points, linesEnd, t);
    cpu.addLines(linesNow);
    placeCamera(cpu);
    const RgbImage reference = cpu.renderImage(320, 240);
    const auto d = ms::test::compareImages(shader, reference, 24);
    EXPECT_LT(d.fractionDifferent, 0.005) << "t = " << t;

    // The CPU positions follow t, and the silhouette's extreme points project where the image ends.
    EXPECT_LT((gpu.surfaceMesh(surface).vertices[5] - now.vertices[5]).norm(), 1e-12);
    int rightmost = 0, leftmost = 0;
    for (int v = 0; v < now.vertexCount(); ++v) {
      if (now.vertices[v].x() > now.vertices[rightmost].x()) rightmost = v;
      if (now.vertices[v].x() < now.vertices[leftmost].x()) leftmost = v;
    }
    for (int v : {rightmost, leftmost}) {
      const auto at = gpu.worldToDisplay(now.vertices[v]);
      ASSERT_TRUE(at);
      const int x = static_cast<int>(at->x()), y = static_cast<int>(at->y());
      const int inward = v == rightmost ? -3 : 3;
      EXPECT_FALSE(isBackground(shader, x + inward, y)) << "t = " << t << " vertex " << v;
      EXPECT_TRUE(isBackground(shader, x - inward, y)) << "t = " << t << " vertex " << v;
    }
    // A line point at t is drawn (dark) at its projection.
    const auto linePixel = gpu.worldToDisplay(linesNow.points[20]);
    ASSERT_TRUE(linePixel);
    int darkest = 255;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        darkest = std::min(darkest, static_cast<int>(shader.at(static_cast<int>(linePixel->x()) + dx, static_cast<int>(linePixel->y()) + dy)[1]));
      }
    }
    EXPECT_LT(darkest, 60) << "t = " << t;
    // Picking follows t: the ray through the projection of the front-most vertex at t hits it.
    int front = 0;
    for (int v = 0; v < now.vertexCount(); ++v) {
      if (now.vertices[v].z() > now.vertices[front].z()) front = v;
    }
    const auto frontPixel = gpu.worldToDisplay(now.vertices[front]);
    ASSERT_TRUE(frontPixel);
    const auto picked = gpu.pick(frontPixel->x(), frontPixel->y());
    ASSERT_TRUE(picked);
    EXPECT_LT((picked->position - now.vertices[front]).norm(), 1e-6) << "t = " << t;
  }
}

// A landmark on the morph at t, inside the larger endpoint's surface, keeps its label (as the CPU
// morph shows it): a label is hidden only when the surface hides the landmark at both endpoints.
TEST(GpuMorph, LabelsOfLandmarksOnTheMorphAreShownAsOnTheCpuMorph) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh sphere = ms::makeIcosphere(4);
  const std::vector<Vec3> end = stretched(sphere.vertices, Vec3(1.3, 1.3, 1.3));
  const double t = 0.5;
  const std::vector<Landmark> landmarks{{"L", Vec3(0, 0, 1.17), LandmarkState::Placed, false}};
  auto render = [&](bool gpu) {
    SceneView view;
    view.setViewportSize(320, 240);
    ms::TriangleMesh mesh = sphere;
    if (!gpu) mesh.vertices = lerp(sphere.vertices, end, t);
    const auto surface = view.addSurface(mesh, flatRed());
    if (gpu) {
      view.setSurfaceMorph(surface, end);
      view.setSurfaceMorphT(surface, t);
    }
    view.setLandmarks(landmarks);
    placeCamera(view);
    return std::make_pair(view.renderImage(320, 240), view.worldToDisplay(landmarks[0].position));
  };
  const auto [shader, anchor] = render(true);
  const auto [reference, unused] = render(false);
  ASSERT_TRUE(anchor);
  int labelPixels = 0, differing = 0;
  for (int y = static_cast<int>(anchor->y()) - 40; y < static_cast<int>(anchor->y()); ++y) {
    for (int x = static_cast<int>(anchor->x()); x < static_cast<int>(anchor->x()) + 40; ++x) {
      const auto a = shader.at(x, y), b = reference.at(x, y);
      labelPixels += b[0] < 110 && b[1] < 60;  // the label's dark box (over the red surface) in the CPU morph's image
      differing += std::abs(a[0] - b[0]) > 60 || std::abs(a[1] - b[1]) > 60;
    }
  }
  EXPECT_GT(labelPixels, 40);
  EXPECT_LT(differing, 20);
}

TEST(GpuMorph, NewPositionsEndTheMorphAndBadInputIsRefused) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh sphere = ms::makeIcosphere(3);
  SceneView view;
  const auto surface = view.addSurface(sphere, flatRed());
  EXPECT_THROW(view.setSurfaceMorphT(surface, 0.5), ms::InvalidInputError);  // no morph yet
  EXPECT_THROW(view.setSurfaceMorph(surface, std::vector<Vec3>(3, Vec3::Zero())), ms::InvalidInputError);
  view.setSurfaceMorph(surface, stretched(sphere.vertices, Vec3(2, 1, 1)));
  EXPECT_THROW(view.setSurfaceMorphT(surface, 1.5), ms::InvalidInputError);
  view.setSurfaceMorphT(surface, 1.0);
  placeCamera(view);
  const RgbImage wide = view.renderImage(200, 150);
  view.setSurfacePositions(surface, sphere.vertices);  // the plain sphere again, no morph
  const RgbImage round = view.renderImage(200, 150);
  EXPECT_THROW(view.setSurfaceMorphT(surface, 0.5), ms::InvalidInputError);
  auto width = [](const RgbImage& image) {
    int count = 0;
    for (int x = 0; x < image.width; ++x) count += !isBackground(image, x, image.height / 2);
    return count;
  };
  EXPECT_GT(width(wide), 1.7 * width(round));
}

TEST(Culling, ClosedSpheresOfEitherOrientationCoverTheSamePixels) {
  REQUIRE_DISPLAY();
  ms::TriangleMesh outward = ms::makeIcosphere(3);
  ms::TriangleMesh inward = outward;
  for (ms::Triangle& t : inward.triangles) std::swap(t[1], t[2]);
  ms::TriangleMesh open = outward;  // not closed: nothing is culled
  open.triangles.resize(open.triangles.size() - 1);
  auto render = [](const ms::TriangleMesh& mesh) {
    SceneView view;
    view.addSurface(mesh, flatRed());
    placeCamera(view);
    return view.renderImage(200, 150);
  };
  const RgbImage a = render(outward), b = render(inward), c = render(open);
  int covered = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      covered += !isBackground(a, x, y);
      EXPECT_EQ(isBackground(a, x, y), isBackground(b, x, y)) << x << ", " << y;
    }
  }
  EXPECT_GT(covered, 2000);
  EXPECT_LT(ms::test::compareImages(a, c, 24).fractionDifferent, 0.002);
}

// A texture of four vertical colour bands by u (φ quadrants) and a dark top half (θ < 90°).
TextureImage quadrantTexture() {
  TextureImage image;
  image.width = 64;
  image.height = 32;
  image.rgba.resize(4 * 64 * 32);
  const std::uint8_t bands[4][3] = {{230, 30, 30}, {30, 200, 30}, {30, 30, 230}, {230, 230, 30}};
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 64; ++x) {
      std::uint8_t* p = &image.rgba[4 * (y * 64 + x)];
      const double dim = y < 16 ? 0.5 : 1.0;  // first rows: v = 0, the north pole side
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(bands[x / 16][k] * dim);
      p[3] = 255;
    }
  }
  return image;
}

// The band expected at a sphere direction in grid frame `frame`.
std::array<int, 3> expectedColour(const Vec3& direction, const Eigen::Matrix3d& frame) {
  const Vec3 q = frame * direction.normalized();
  double phi = std::atan2(q.x(), q.z());
  if (phi < 0) phi += 2 * kPi;
  const int band = std::min(3, static_cast<int>(phi / (kPi / 2)));
  const int bands[4][3] = {{230, 30, 30}, {30, 200, 30}, {30, 30, 230}, {230, 230, 30}};
  const double dim = q.y() > 0 ? 0.5 : 1.0;
  return {static_cast<int>(bands[band][0] * dim), static_cast<int>(bands[band][1] * dim), static_cast<int>(bands[band][2] * dim)};
}

TEST(SphericalTexture, EachFragmentShowsItsSphericalCoordinates) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh sphere = ms::makeIcosphere(5);
  SceneView view;
  view.setViewportSize(300, 300);
  SurfaceStyle style;
  style.lit = false;
  const auto surface = view.addSurface(sphere, style);
  Eigen::Matrix3d frame = Eigen::AngleAxisd(0.7, Vec3(0.2, 1, 0.4).normalized()).toRotationMatrix();
  view.setSphericalTexture(surface, quadrantTexture(), sphere.vertices, frame);
  view.setCameraFitting(Vec3(0.3, 0.4, 1.0), Vec3(0, 1, 0));
  for (int round = 0; round < 2; ++round) {
    if (round == 1) {  // a new frame: only the uniform changes
      frame = Eigen::AngleAxisd(2.1, Vec3(1, 0.3, -0.2).normalized()).toRotationMatrix();
      view.setSphericalTextureFrame(surface, frame);
    }
    const RgbImage image = view.renderImage(300, 300);
    int checked = 0, wrong = 0;
    for (int y = 20; y < 280; y += 7) {
      for (int x = 20; x < 280; x += 7) {
        const auto hit = view.pick(x + 0.5, y + 0.5);
        if (!hit) continue;
        // Skip pixels within a degree of a band or hemisphere boundary (bilinear filtering there).
        const Vec3 q = frame * hit->position.normalized();
        const double phi = std::atan2(q.x(), q.z());
        const double toBoundary = std::abs(std::remainder(phi, kPi / 2));
        if (toBoundary < 0.06 || std::abs(q.y()) < 0.03) continue;
        const auto want = expectedColour(hit->position, frame);
        const auto c = image.at(x, y);
        ++checked;
        if (std::max({std::abs(c[0] - want[0]), std::abs(c[1] - want[1]), std::abs(c[2] - want[2])}) > 24) ++wrong;
      }
    }
    EXPECT_GT(checked, 300);
    EXPECT_EQ(wrong, 0) << "round " << round;
  }
  EXPECT_THROW(view.setSphericalTexture(surface, quadrantTexture(), std::vector<Vec3>(4, Vec3(0, 0, 1)), frame),
               ms::InvalidInputError);
}


// Flat lines are ribbons widened by the vertex shader (line_ribbons.h): a horizontal, a vertical
// and a diagonal line of width w (at a 1000-pixel-high image: w pixels) cover w pixels across, at
// every point along them, in one image and in a tiled one; thinner than a pixel they stay a pixel.
TEST(LineRibbons, CoverTheirWidthInPixelsAcrossEverywhereAlong) {
  REQUIRE_DISPLAY();
  LineSet lines;
  lines.points = {Vec3(-0.8, 0.5, 0), Vec3(0.8, 0.5, 0), Vec3(-0.5, -0.8, 0), Vec3(-0.5, 0.3, 0), Vec3(0.0, -0.8, 0),
                  Vec3(0.8, 0.0, 0)};
  lines.polylines = {{0, 1}, {2, 3}, {4, 5}};
  for (double width : {6.0, 0.3}) {
    SceneView view;
    LineStyle style;
    style.width = width;
    style.color = {0, 0, 0};
    view.addLines(lines, style);
    view.setBackground(kWhite);
    view.setViewportSize(1000, 1000);
    CameraPose pose;
    pose.position = Vec3(0, 0, 4);
    pose.viewAngleDegrees = 28.0;
    view.setCamera(pose);
    const int expected = std::max(1, static_cast<int>(std::lround(width)));
    const RgbImage whole = view.renderImage(1000, 1000);
    const std::vector<std::uint8_t> tiled = view.renderRgba(1000, 1000, false, 400);  // 3 x 3 tiles, top row first
    for (const bool inTiles : {false, true}) {
      const auto dark = [&](int x, int y) {
        return (inTiles ? tiled[4 * (static_cast<std::size_t>(y) * 1000 + x)] : whole.at(x, y)[0]) < 128;
      };
      const std::string where = "width " + std::to_string(width) + (inTiles ? ", tiled" : ", whole");
      for (int x = 150; x <= 850; x += 50) {  // across the horizontal line
        int count = 0;
        for (int y = 0; y < 320; ++y) count += dark(x, y) ? 1 : 0;  // above the vertical line's top (row 350)
        EXPECT_NEAR(count, expected, 1) << where << ", column " << x;
      }
      for (int y = 350; y <= 800; y += 50) {  // across the vertical line
        int count = 0;
        for (int x = 0; x < 500; ++x) count += dark(x, y) ? 1 : 0;
        EXPECT_NEAR(count, expected, 1) << where << ", row " << y;
      }
      // Across the 45-degree line a row meets it over w * sqrt(2) pixels.
      for (int y = 600; y <= 850; y += 50) {
        int count = 0;
        for (int x = 500; x < 1000; ++x) count += dark(x, y) ? 1 : 0;
        EXPECT_NEAR(count, expected * std::sqrt(2.0), 1.5) << where << ", diagonal row " << y;
      }
    }
  }
}

// The light kit's shading as SceneView's lit surfaces draw it (detail::addDirectionalLightingShader:
// the specular power as a chain of products) against VTK's own lighting code, in one bare VTK scene
// rendered twice: a perspective camera (the view direction varies per fragment), a strong
// specular so the highlights count, an integer and a non-integer specular power, solid and
// colour-mapped (scalars interpolated through VTK's colour texture) surfaces.
// Per vertex (addVertexDirectionalLightingShader): dense spheres with their back faces culled, or,
// turned inside out, their front faces.
enum class Lighting { Vtk, VtkCulled, PerFragment, PerVertex, PerVertexInsideOut };

RgbImage renderLitSpheres(Lighting lighting, double specularPower, int resolution = 48) {
  const bool insideOut = lighting == Lighting::PerVertexInsideOut;
  std::string why;
  const std::shared_ptr<void> display = ms::viz::detail::openXDisplay(&why);
  EXPECT_TRUE(display) << why;
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkLightKit> lights;
  lights->AddLightsToRenderer(renderer);
  for (int k = 0; k < 2; ++k) {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(1.2 * k - 0.6, 0.0, 0.0);
    sphere->SetRadius(0.55);
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(2 * resolution / 3);
    vtkNew<vtkPolyDataNormals> turned;  // inside out: triangles and normals reversed
    turned->SetInputConnection(sphere->GetOutputPort());
    turned->SplittingOff();
    turned->ConsistencyOn();
    turned->AutoOrientNormalsOff();
    turned->SetFlipNormals(insideOut);
    turned->Update();
    vtkPolyData* poly = turned->GetOutput();
    vtkNew<vtkDoubleArray> height;
    height->SetName("height");
    for (vtkIdType p = 0; p < poly->GetNumberOfPoints(); ++p) height->InsertNextValue(poly->GetPoint(p)[1]);
    poly->GetPointData()->SetScalars(height);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetScalarVisibility(k == 1);
    mapper->SetScalarRange(-0.55, 0.55);
    mapper->InterpolateScalarsBeforeMappingOn();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    property->SetColor(0.85, 0.72, 0.55);
    property->SetInterpolationToPhong();
    property->SetAmbient(0.15);
    property->SetDiffuse(0.68);
    property->SetSpecular(0.5);
    property->SetSpecularPower(specularPower);
    if (lighting == Lighting::PerFragment) ms::viz::detail::addDirectionalLightingShader(*actor, 5);
    if (lighting == Lighting::PerVertex || insideOut) {
      ms::viz::detail::addVertexDirectionalLightingShader(*actor, 5, insideOut);
      if (insideOut) property->FrontfaceCullingOn();
    }
    if (lighting == Lighting::PerVertex || lighting == Lighting::VtkCulled) property->BackfaceCullingOn();
    renderer->AddActor(actor);
  }
  renderer->GetActiveCamera()->SetPosition(0.3, 0.6, 3.5);
  renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  renderer->GetActiveCamera()->SetViewAngle(40);
  vtkNew<vtkRenderWindow> window;
  window->SetDisplayId(display.get());
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(240, 160);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, 239, 159, 0, pixels);
  RgbImage image;
  image.width = 240;
  image.height = 160;
  image.pixels.assign(pixels->GetPointer(0), pixels->GetPointer(0) + 3 * 240 * 160);
  window->Finalize();
  return image;
}

TEST(DirectionalLighting, DrawsWhatVtksOwnLightingCodeDraws) {
  REQUIRE_DISPLAY();
  for (double power : {40.0, 12.5}) {
    const RgbImage vtk = renderLitSpheres(Lighting::Vtk, power);
    const RgbImage ours = renderLitSpheres(Lighting::PerFragment, power);
    const auto d = ms::test::compareImages(ours, vtk, 2);
    EXPECT_TRUE(d.sameSize);
    EXPECT_LE(d.maxDifference, 3) << "specular power " << power;
    EXPECT_LT(d.fractionDifferent, 0.001) << "specular power " << power;
    // Not a blank or unlit image: the highlight and the shading span a wide range of grey values.
    int darkest = 255, brightest = 0;
    for (std::size_t i = 0; i < ours.pixels.size(); i += 3) {
      const int g = ours.pixels[i + 1];
      if (ours.pixels[i] == 255 && g == 255) continue;  // background
      darkest = std::min(darkest, g);
      brightest = std::max(brightest, g);
    }
    EXPECT_GT(brightest - darkest, 100) << "specular power " << power;
  }
}

// Interpolated per-vertex lighting on spheres whose triangles cover about two pixels: VTK's own
// per-fragment image within a few grey levels (the strong specular of these spheres makes
// the highlights the hardest part), from outside and from inside out (VTK's image with the same
// faces culled: culling alone changes a few silhouette pixels).
TEST(DirectionalLighting, PerVertexOnADenseSurfaceDrawsWhatVtkDrawsPerFragment) {
  REQUIRE_DISPLAY();
  const RgbImage vtk = renderLitSpheres(Lighting::VtkCulled, 40.0, 150);  // the same silhouettes
  for (Lighting lighting : {Lighting::PerVertex, Lighting::PerVertexInsideOut}) {
    const RgbImage ours = renderLitSpheres(lighting, 40.0, 150);
    const auto d = ms::test::compareImages(ours, vtk, 1);
    const bool insideOut = lighting == Lighting::PerVertexInsideOut;
    EXPECT_TRUE(d.sameSize);
    EXPECT_LE(d.maxDifference, 4) << "inside out " << insideOut;
    EXPECT_LT(d.fractionDifferent, 0.01) << "inside out " << insideOut;
  }
}

TEST(DirectionalLighting, PowerCodeIsAChainOfProductsForIntegerPowers) {
  EXPECT_EQ(ms::viz::detail::glslPowerCode("p", "x", 40.0).find("pow("), std::string::npos);
  EXPECT_NE(ms::viz::detail::glslPowerCode("p", "x", 12.5).find("pow(x, 12.5"), std::string::npos);
  // x^40 = x^8 · x^32: five squarings and two products after p = 1.
  const std::string code = ms::viz::detail::glslPowerCode("p", "x", 40.0);
  int squarings = 0, products = 0;
  for (std::size_t at = 0; (at = code.find("pSquare *= pSquare", at)) != std::string::npos; ++at) ++squarings;
  for (std::size_t at = 0; (at = code.find("p *= pSquare", at)) != std::string::npos; ++at) ++products;
  EXPECT_EQ(squarings, 5);
  EXPECT_EQ(products, 2);
}

}  // namespace
