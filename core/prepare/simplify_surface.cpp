// OpenMesh quadric decimation; kept in its own translation unit.
#include "core/prepare/simplify_surface.h"

// GCC 12 reports a false "may be used uninitialized" inside OpenMesh's default-constructed
// VectorT property storage (inlined from OpenMesh/Core/Utils/Property.hh); nothing of ours.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/Observer.hh>

#include <string>

#include "core/common/errors.h"

namespace ms {
namespace {

struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};
using OmMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;
using Decimater = OpenMesh::Decimater::DecimaterT<OmMesh>;

// Forwards the decimater's progress to ms::Progress; a cancellation stops the decimation early.
class ProgressObserver : public OpenMesh::Decimater::Observer {
public:
  ProgressObserver(const Progress& progress, size_t collapsesNeeded)
      : Observer(1000), progress_(progress), needed_(collapsesNeeded) {}
  void notify(size_t step) override {
    progress_.report(needed_ > 0 ? static_cast<double>(step) / static_cast<double>(needed_) : 1.0, "simplifying");
  }
  bool abort() const override { return progress_.cancelled(); }

private:
  const Progress& progress_;
  size_t needed_;
};

}  // namespace

SimplifyResult simplifySurface(const TriangleMesh& mesh, const SimplifyOptions& options, const Progress& progress) {
  if (options.targetVertices < 4)
    throw InvalidInputError("Cannot simplify to " + std::to_string(options.targetVertices) +
                            " vertices: a closed surface needs at least 4.");
  SimplifyResult result;
  result.verticesBefore = mesh.vertexCount();
  if (mesh.vertexCount() <= options.targetVertices) {
    result.mesh = mesh;
    result.verticesAfter = mesh.vertexCount();
    return result;
  }
  progress.step(0.0, "simplifying");

  OmMesh om;
  om.reserve(mesh.vertices.size(), 3 * mesh.triangles.size() / 2, mesh.triangles.size());
  std::vector<OmMesh::VertexHandle> handles;
  handles.reserve(mesh.vertices.size());
  for (const Vec3& p : mesh.vertices) handles.push_back(om.add_vertex(OmMesh::Point(p.x(), p.y(), p.z())));
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const OmMesh::FaceHandle added = om.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
    if (!added.is_valid())
      throw InvalidInputError("Cannot simplify: triangle " + std::to_string(f) +
                              " makes the mesh non-manifold (repair it first).");
  }
  om.update_face_normals();

  Decimater decimater(om);
  OpenMesh::Decimater::ModQuadricT<OmMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OmMesh>::Handle normalFlipping;
  OpenMesh::Decimater::ModAspectRatioT<OmMesh>::Handle aspectRatio;
  decimater.add(quadric);
  decimater.add(normalFlipping);
  decimater.add(aspectRatio);
  decimater.module(quadric).unset_max_err();  // the quadric error only orders the collapses
  decimater.module(normalFlipping).set_max_normal_deviation(options.maxNormalFlipDegrees);
  // Binary: a collapse may not leave a triangle thinner than 1 : maxAspectRatio unless its
  // neighbourhood was already that thin (no slivers, no zero-area faces).
  decimater.module(aspectRatio).set_binary(true);
  decimater.module(aspectRatio).set_aspect_ratio(static_cast<float>(options.maxAspectRatio));
  if (!decimater.initialize()) throw NumericalError("The OpenMesh decimater could not be initialized.");
  ProgressObserver observer(progress, static_cast<size_t>(mesh.vertexCount() - options.targetVertices));
  decimater.set_observer(&observer);
  decimater.decimate_to(static_cast<size_t>(options.targetVertices));
  decimater.set_observer(nullptr);
  progress.throwIfCancelled();
  om.garbage_collection();

  result.mesh.vertices.reserve(om.n_vertices());
  for (const OmMesh::VertexHandle v : om.vertices()) {
    const OmMesh::Point& p = om.point(v);
    result.mesh.vertices.emplace_back(p[0], p[1], p[2]);
  }
  result.mesh.triangles.reserve(om.n_faces());
  for (const OmMesh::FaceHandle f : om.faces()) {
    Triangle t{};
    int k = 0;
    for (const OmMesh::VertexHandle v : om.fv_range(f)) t[k++] = v.idx();
    result.mesh.triangles.push_back(t);
  }
  result.verticesAfter = result.mesh.vertexCount();
  progress.step(1.0, "simplifying");
  return result;
}

}  // namespace ms
