#include "core/topology/mesh_repair.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "core/common/errors.h"
#include "core/mesh/disjoint_sets.h"
#include "core/topology/face_defects.h"
#include "core/topology/face_orientation.h"
#include "core/topology/mesh_edges.h"
#include "core/topology/topology_problems.h"

namespace ms {
namespace {

// The mesh being repaired, with the input index of every face and vertex.
struct WorkingMesh {
  TriangleMesh mesh;
  std::vector<int> originalVertex;
  std::vector<int> originalFace;
};

void keepFaces(WorkingMesh& w, const std::vector<char>& keep) {
  size_t out = 0;
  for (size_t f = 0; f < w.mesh.triangles.size(); ++f) {
    if (!keep[f]) continue;
    w.mesh.triangles[out] = w.mesh.triangles[f];
    w.originalFace[out] = w.originalFace[f];
    ++out;
  }
  w.mesh.triangles.resize(out);
  w.originalFace.resize(out);
}

void keepVertices(WorkingMesh& w, const std::vector<char>& keep) {
  std::vector<int> newIndex(w.mesh.vertices.size(), -1);
  int out = 0;
  for (size_t v = 0; v < w.mesh.vertices.size(); ++v) {
    if (!keep[v]) continue;
    newIndex[v] = out;
    w.mesh.vertices[out] = w.mesh.vertices[v];
    w.originalVertex[out] = w.originalVertex[v];
    ++out;
  }
  w.mesh.vertices.resize(static_cast<size_t>(out));
  w.originalVertex.resize(static_cast<size_t>(out));
  for (Triangle& t : w.mesh.triangles) {
    for (int& v : t) v = newIndex[v];
  }
}

MeshRepairChange dropFlaggedFaces(WorkingMesh& w, const std::vector<char>& flagged, const std::string& repair,
                                  const std::string& singular, const std::string& plural) {
  std::vector<char> keep(flagged.size());
  int dropped = 0;
  for (size_t f = 0; f < flagged.size(); ++f) {
    keep[f] = flagged[f] ? 0 : 1;
    dropped += flagged[f];
  }
  keepFaces(w, keep);
  return {repair, dropped, dropped == 0 ? "no " + plural + " found: nothing removed."
                                        : "removed " + countOf(dropped, singular, plural) + "."};
}

MeshRepairChange keepLargestComponent(WorkingMesh& w) {
  const TriangleMesh& m = w.mesh;
  DisjointSets sets(m.vertexCount());
  for (const Triangle& t : m.triangles) {
    if (hasRepeatedVertex(t)) continue;
    sets.unite(t[0], t[1]);
    sets.unite(t[0], t[2]);
  }
  // Faces per component root, and the order in which components first appear.
  std::vector<int> facesOfRoot(m.vertices.size(), 0);
  std::vector<int> roots;
  for (const Triangle& t : m.triangles) {
    if (hasRepeatedVertex(t)) continue;
    const int root = sets.find(t[0]);
    if (facesOfRoot[root]++ == 0) roots.push_back(root);
  }
  if (roots.size() <= 1) return {"largest-component", 0, "the mesh has at most one connected component: nothing removed."};
  int best = roots.front();
  for (int root : roots) {
    if (facesOfRoot[root] > facesOfRoot[best]) best = root;
  }
  std::vector<char> referencedBefore = findUnreferencedVertices(m);
  std::vector<char> keepFace(m.triangles.size());
  int removedFaces = 0;
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    const Triangle& t = m.triangles[f];
    bool inLargest = true;
    for (int v : t) inLargest = inLargest && sets.find(v) == best;
    keepFace[f] = inLargest ? 1 : 0;
    removedFaces += inLargest ? 0 : 1;
  }
  const int totalFaces = w.mesh.triangleCount();
  keepFaces(w, keepFace);
  // Drop the vertices only the removed faces used; vertices that were unreferenced stay.
  const std::vector<char> unreferencedAfter = findUnreferencedVertices(w.mesh);
  std::vector<char> keepVertex(w.mesh.vertices.size());
  int removedVertices = 0;
  for (size_t v = 0; v < keepVertex.size(); ++v) {
    const bool usedBefore = !referencedBefore[v];
    keepVertex[v] = usedBefore && unreferencedAfter[v] ? 0 : 1;
    removedVertices += keepVertex[v] ? 0 : 1;
  }
  keepVertices(w, keepVertex);
  const int others = static_cast<int>(roots.size()) - 1;
  return {"largest-component", removedFaces,
          "kept the largest of " + formatCount(static_cast<long>(roots.size())) + " connected components (" +
              formatCount(facesOfRoot[best]) + " of " + formatCount(totalFaces) + " faces); removed " +
              countOf(removedFaces, "face", "faces") + " and " + countOf(removedVertices, "vertex", "vertices") +
              " of the other " + formatCount(others) + "."};
}

// Signed volume of a closed patch, from the centroid of its corners (keeps the terms small).
double patchSignedVolume(const TriangleMesh& m, const std::vector<int>& faces) {
  Vec3 origin = Vec3::Zero();
  for (int f : faces) {
    for (int v : m.triangles[f]) origin += m.vertices[v];
  }
  origin /= static_cast<double>(3 * faces.size());
  double volume = 0.0;
  for (int f : faces) {
    const Triangle& t = m.triangles[f];
    volume += (m.vertices[t[0]] - origin).dot((m.vertices[t[1]] - origin).cross(m.vertices[t[2]] - origin));
  }
  return volume / 6.0;
}

void flipFace(Triangle& t) { std::swap(t[1], t[2]); }

void orient(WorkingMesh& w, std::vector<MeshRepairChange>& changes, std::vector<std::string>& warnings) {
  TriangleMesh& m = w.mesh;
  const MeshEdges edges = buildMeshEdges(m);
  const FaceOrientation orientation = orientFaces(m, edges);
  int flipped = 0;
  for (int f = 0; f < m.triangleCount(); ++f) {
    if (!orientation.flip[f]) continue;
    flipFace(m.triangles[f]);
    ++flipped;
  }
  changes.push_back({"orient", flipped,
                     flipped == 0 ? "the orientation was already consistent: no face flipped to agree with its neighbours."
                                  : "flipped " + countOf(flipped, "face", "faces") +
                                        " to agree with their neighbours (the smaller side of each disagreement)."});

  std::vector<std::vector<int>> facesOfPatch(static_cast<size_t>(orientation.patchCount));
  for (int f = 0; f < m.triangleCount(); ++f) {
    if (orientation.patchOfFace[f] >= 0) facesOfPatch[orientation.patchOfFace[f]].push_back(f);
  }
  int reversedPatches = 0, reversedFaces = 0, openPatches = 0;
  for (int p = 0; p < orientation.patchCount; ++p) {
    if (!orientation.patchOrientable[p]) {
      warnings.push_back("a patch of " + countOf(orientation.patchFaces[p], "face", "faces") +
                         " is not orientable (like a Moebius strip); its faces were left as they were.");
      continue;
    }
    if (!orientation.patchClosed[p]) {
      ++openPatches;
      continue;
    }
    if (patchSignedVolume(m, facesOfPatch[p]) >= 0.0) continue;
    ++reversedPatches;
    for (int f : facesOfPatch[p]) flipFace(m.triangles[f]);
    reversedFaces += static_cast<int>(facesOfPatch[p].size());
  }
  std::string outward = reversedPatches == 0
                            ? "every closed patch already pointed outward: none reversed."
                            : "reversed " + countOf(reversedPatches, "closed patch", "closed patches") + " (" +
                                  countOf(reversedFaces, "face", "faces") +
                                  ") whose signed volume was negative, so that it points outward.";
  if (openPatches > 0) {
    outward += " " + countOf(openPatches, "open patch keeps", "open patches keep") +
               " the direction most of its faces had: outward is undefined for an open surface.";
  }
  changes.push_back({"orient", reversedFaces, outward});
}

}  // namespace

MeshRepairResult repairMesh(const TriangleMesh& mesh, const MeshRepairOptions& options, const Progress& progress) {
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    for (int v : mesh.triangles[f]) {
      if (v < 0 || v >= mesh.vertexCount()) {
        throw InvalidInputError("Face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                ", but the mesh has " + std::to_string(mesh.vertexCount()) + " vertices.");
      }
    }
  }
  WorkingMesh w{mesh, std::vector<int>(mesh.vertices.size()), std::vector<int>(mesh.triangles.size())};
  for (size_t v = 0; v < w.originalVertex.size(); ++v) w.originalVertex[v] = static_cast<int>(v);
  for (size_t f = 0; f < w.originalFace.size(); ++f) w.originalFace[f] = static_cast<int>(f);
  MeshRepairResult result;

  progress.step(0.0, "repairing");
  if (options.dropDegenerateFaces) {
    result.changes.push_back(dropFlaggedFaces(w, findDegenerateFaces(w.mesh, options.degenerateAreaRelative),
                                              "drop-degenerate", "degenerate face (zero area or a repeated vertex)",
                                              "degenerate faces (zero area or a repeated vertex)"));
  }
  progress.step(0.2, "repairing");
  if (options.dropDuplicateFaces) {
    result.changes.push_back(dropFlaggedFaces(w, findDuplicateFaces(w.mesh), "drop-duplicates",
                                              "duplicate face (the same three vertices as an earlier face)",
                                              "duplicate faces (the same three vertices as an earlier face)"));
  }
  progress.step(0.4, "repairing");
  if (options.keepLargestComponent) result.changes.push_back(keepLargestComponent(w));
  progress.step(0.6, "repairing");
  if (options.orient) orient(w, result.changes, result.warnings);
  progress.step(0.8, "repairing");
  if (options.dropUnreferencedVertices) {
    const std::vector<char> unreferenced = findUnreferencedVertices(w.mesh);
    std::vector<char> keep(unreferenced.size());
    int dropped = 0;
    for (size_t v = 0; v < keep.size(); ++v) {
      keep[v] = unreferenced[v] ? 0 : 1;
      dropped += unreferenced[v];
    }
    keepVertices(w, keep);
    result.changes.push_back({"drop-unreferenced", dropped,
                              dropped == 0 ? "no unreferenced vertices found: nothing removed."
                                           : "removed " + countOf(dropped, "unreferenced vertex", "unreferenced vertices") +
                                                 " (used by no face)."});
  }
  progress.step(1.0, "repairing");
  result.mesh = std::move(w.mesh);
  result.originalVertex = std::move(w.originalVertex);
  result.originalFace = std::move(w.originalFace);
  return result;
}

}  // namespace ms
