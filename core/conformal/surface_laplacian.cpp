#include "core/conformal/surface_laplacian.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ms {

bool cotangentLaplacianValues(const TriangleMesh& mesh, const ClosedSurfaceGraph& graph, std::vector<double>& values) {
  values.assign(graph.rowIndex.size(), 0.0);
  bool finite = true;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    const Vec3& p0 = mesh.vertices[tri[0]];
    const Vec3& p1 = mesh.vertices[tri[1]];
    const Vec3& p2 = mesh.vertices[tri[2]];
    const Vec3 e0 = p2 - p1, e1 = p0 - p2, e2 = p1 - p0;  // edge opposite corner k
    const double doubleArea = e0.cross(e1).norm();
    // cot(angle at corner k) = <a, b> / |a x b| for the two edges leaving corner k.
    const double half = 0.5 / doubleArea;
    const double w[3] = {-e1.dot(e2) * half, -e2.dot(e0) * half, -e0.dot(e1) * half};
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(w[k])) finite = false;
      values[graph.edgeSlot[t][k]] -= w[k];
      values[graph.diagonalSlot(tri[(k + 1) % 3])] += w[k];
      values[graph.diagonalSlot(tri[(k + 2) % 3])] += w[k];
    }
  }
  return finite;
}

void uniformLaplacianValues(const ClosedSurfaceGraph& graph, std::vector<double>& values) {
  values.assign(graph.rowIndex.size(), 0.0);
  for (int j = 0; j < graph.vertexCount; ++j)
    for (int s = graph.columnStart[j] + 1; s < graph.columnStart[j + 1]; ++s) {
      values[s] = -1.0;
      values[graph.diagonalSlot(j)] += 1.0;
      values[graph.diagonalSlot(graph.rowIndex[s])] += 1.0;
    }
}

int clampEdgeWeights(const ClosedSurfaceGraph& graph, double floorRelative, std::vector<double>& values) {
  double sum = 0.0;
  for (int j = 0; j < graph.vertexCount; ++j)
    for (int s = graph.columnStart[j] + 1; s < graph.columnStart[j + 1]; ++s) sum += std::abs(values[s]);
  const double floor = floorRelative * sum / std::max(graph.edgeCount, 1);
  int raised = 0;
  for (int j = 0; j < graph.vertexCount; ++j) values[graph.diagonalSlot(j)] = 0.0;
  for (int j = 0; j < graph.vertexCount; ++j)
    for (int s = graph.columnStart[j] + 1; s < graph.columnStart[j + 1]; ++s) {
      if (-values[s] < floor) {
        values[s] = -floor;
        ++raised;
      }
      values[graph.diagonalSlot(j)] -= values[s];
      values[graph.diagonalSlot(graph.rowIndex[s])] -= values[s];
    }
  return raised;
}

void applyDirichlet(const ClosedSurfaceGraph& graph, const std::vector<int>& fixed, const Eigen::MatrixXd& fixedValues,
                    std::vector<double>& values, Eigen::MatrixXd& rhs) {
  std::vector<int> fixedRow(graph.vertexCount, -1);
  for (size_t k = 0; k < fixed.size(); ++k) fixedRow[fixed[k]] = static_cast<int>(k);
  for (int j = 0; j < graph.vertexCount; ++j) {
    const int fj = fixedRow[j];
    for (int s = graph.columnStart[j] + 1; s < graph.columnStart[j + 1]; ++s) {
      const int i = graph.rowIndex[s];
      const int fi = fixedRow[i];
      if (fj < 0 && fi < 0) continue;
      if (fj >= 0 && fi < 0) rhs.row(i) -= values[s] * fixedValues.row(fj);
      if (fi >= 0 && fj < 0) rhs.row(j) -= values[s] * fixedValues.row(fi);
      values[s] = 0.0;
    }
  }
  for (size_t k = 0; k < fixed.size(); ++k) {
    values[graph.diagonalSlot(fixed[k])] = 1.0;
    rhs.row(fixed[k]) = fixedValues.row(static_cast<int>(k));
  }
}

}  // namespace ms
