#include "core/prepare/mesh_components.h"

#include "core/mesh/disjoint_sets.h"

namespace ms {

std::vector<int> triangleComponents(const TriangleMesh& mesh, int* componentCount) {
  DisjointSets sets(static_cast<int>(mesh.vertices.size()));
  for (const Triangle& t : mesh.triangles)
    for (int k = 1; k < 3; ++k) sets.unite(t[0], t[k]);
  std::vector<int> idOfRoot(mesh.vertices.size(), -1);
  std::vector<int> component(mesh.triangles.size());
  int count = 0;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const int root = sets.find(mesh.triangles[f][0]);
    if (idOfRoot[root] < 0) idOfRoot[root] = count++;
    component[f] = idOfRoot[root];
  }
  if (componentCount) *componentCount = count;
  return component;
}

LargestComponentResult keepLargestComponent(const TriangleMesh& mesh) {
  LargestComponentResult result;
  int count = 0;
  const std::vector<int> component = triangleComponents(mesh, &count);
  result.componentsBefore = count;
  std::vector<double> area(count, 0.0);
  for (int f = 0; f < mesh.triangleCount(); ++f) area[component[f]] += triangleArea(mesh, f);
  int largest = 0;
  for (int c = 1; c < count; ++c)
    if (area[c] > area[largest]) largest = c;

  std::vector<int> newIndex(mesh.vertices.size(), -1);
  std::vector<char> used(mesh.vertices.size(), 0);
  for (int f = 0; f < mesh.triangleCount(); ++f)
    if (component[f] == largest)
      for (int v : mesh.triangles[f]) used[v] = 1;
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!used[v]) continue;
    newIndex[v] = result.mesh.vertexCount();
    result.mesh.vertices.push_back(mesh.vertices[v]);
  }
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (component[f] == largest) {
      result.mesh.triangles.push_back({newIndex[t[0]], newIndex[t[1]], newIndex[t[2]]});
    } else {
      ++result.removedTriangles;
      result.removedArea += triangleArea(mesh, f);
    }
  }
  result.removedComponents = count > 0 ? count - 1 : 0;
  return result;
}

}  // namespace ms
