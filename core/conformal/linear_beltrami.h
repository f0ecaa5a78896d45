#pragma once
// Quasi-conformal tools of the FLASH south-pole step (Choi, Lam & Lui 2015, Sec. 3.2; Lui et al.,
// "Texture map and video compression using Beltrami representation", SIAM J. Imaging Sci. 2013).
#include <complex>
#include <vector>

#include "core/conformal/closed_surface_graph.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

using PlanePoint = Eigen::Vector2d;

// Per-triangle Beltrami coefficient of the piecewise-linear map from the planar triangulation
// `plane` to the surface `target` (same triangles), from the first fundamental form in plane
// coordinates: mu = (E - G + 2iF) / (E + G + 2 sqrt(EG - F^2)), so |mu| < 1. Computed for the
// listed triangles only (the others are left 0): the south-pole step needs the cap alone.
std::vector<std::complex<double>> beltramiCoefficients(const std::vector<PlanePoint>& plane, const TriangleMesh& target,
                                                       const std::vector<int>& triangleIds);

// Stiffness matrix of the linear Beltrami solver: the P1 discretization of div(A grad u) = 0 with
// A = 1/(1-|mu|^2) [[(1-rho)^2 + tau^2, -2 tau], [-2 tau, (1+rho)^2 + tau^2]], mu = rho + i tau
// (Lui et al. 2013, Eq. 3.4). For mu = 0 it is the cotangent Laplacian of `plane`. Assembled from
// the listed triangles only.
void linearBeltramiValues(const std::vector<PlanePoint>& plane, const std::vector<Triangle>& triangles,
                          const std::vector<std::complex<double>>& mu, const ClosedSurfaceGraph& graph,
                          const std::vector<int>& triangleIds, std::vector<double>& values);

}  // namespace ms
