#include "core/conformal/linear_beltrami.h"

#include <cmath>

namespace ms {

std::vector<std::complex<double>> beltramiCoefficients(const std::vector<PlanePoint>& plane, const TriangleMesh& target,
                                                       const std::vector<int>& triangleIds) {
  std::vector<std::complex<double>> mu(target.triangles.size());
  for (const int t : triangleIds) {
    const Triangle& tri = target.triangles[t];
    const PlanePoint& p0 = plane[tri[0]];
    const PlanePoint& p1 = plane[tri[1]];
    const PlanePoint& p2 = plane[tri[2]];
    const double doubleArea = (p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x();
    // Gradient of the barycentric coordinate k is (u_k, v_k) / (2 * signed area).
    const double u[3] = {p1.y() - p2.y(), p2.y() - p0.y(), p0.y() - p1.y()};
    const double v[3] = {p2.x() - p1.x(), p0.x() - p2.x(), p1.x() - p0.x()};
    Vec3 dx = Vec3::Zero(), dy = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      dx += u[k] * target.vertices[tri[k]];
      dy += v[k] * target.vertices[tri[k]];
    }
    dx /= doubleArea;
    dy /= doubleArea;
    const double e = dx.squaredNorm(), g = dy.squaredNorm(), f = dx.dot(dy);
    const double denominator = e + g + 2.0 * std::sqrt(std::max(e * g - f * f, 0.0));
    mu[t] = denominator > 0.0 ? std::complex<double>(e - g, 2.0 * f) / denominator : std::complex<double>(0.0, 0.0);
  }
  return mu;
}

void linearBeltramiValues(const std::vector<PlanePoint>& plane, const std::vector<Triangle>& triangles,
                          const std::vector<std::complex<double>>& mu, const ClosedSurfaceGraph& graph,
                          const std::vector<int>& triangleIds, std::vector<double>& values) {
  values.assign(graph.rowIndex.size(), 0.0);
  for (const int t : triangleIds) {
    const Triangle& tri = triangles[t];
    const PlanePoint& p0 = plane[tri[0]];
    const PlanePoint& p1 = plane[tri[1]];
    const PlanePoint& p2 = plane[tri[2]];
    const double u[3] = {p1.y() - p2.y(), p2.y() - p0.y(), p0.y() - p1.y()};
    const double v[3] = {p2.x() - p1.x(), p0.x() - p2.x(), p1.x() - p0.x()};
    const double area4 = 2.0 * std::abs(u[0] * v[1] - u[1] * v[0]);  // 4 * |area|
    const double rho = mu[t].real(), tau = mu[t].imag(), norm2 = std::norm(mu[t]);
    const double scale = 1.0 / ((1.0 - norm2) * area4);
    const double a = (1.0 - 2.0 * rho + norm2) * scale, b = -2.0 * tau * scale, g = (1.0 + 2.0 * rho + norm2) * scale;
    const auto form = [&](int k, int l) { return a * u[k] * u[l] + b * (u[k] * v[l] + u[l] * v[k]) + g * v[k] * v[l]; };
    for (int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3, opposite = (k + 2) % 3;
      values[graph.diagonalSlot(tri[k])] += form(k, k);
      values[graph.edgeSlot[t][opposite]] += form(k, l);
    }
  }
}

}  // namespace ms
