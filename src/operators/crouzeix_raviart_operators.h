#pragma once
// E×E operators for Crouzeix–Raviart elements (piecewise linear, one per edge midpoint, continuous
// only at midpoints). The pattern couples the edges sharing a face. Triangle meshes.
// (Wardetzky, Bergou, Harmon, Zorin, Grinspun, "Discrete Quadratic Curvature Energies", 2007;
// Stein, Wardetzky, Jacobson, Grinspun, "A Simple Discretization of the Vector Dirichlet
// Energy", 2020.) Each kernel writes its output argument.

#include "mesh/mesh_view.h"

#include <Eigen/SparseCore>

#include <complex>

namespace geometrycentral {
namespace surface {

// Stiffness: per face and side h, with opposite corner k, a = e(h.next()), b = e(h.next().next())
// (the two edges at k) and w = 4·w_h = 2 cot θ_k: L_aa += w, L_bb += w, L_ab = L_ba −= w.
void assembleCrouzeixRaviartLaplacian(const MeshView& m, const double* halfedgeCotanWeights,
                                      Eigen::SparseMatrix<double>& L);

// Mass (already diagonal for these elements): M_ee = Σ_{f ∋ e} A_f / 3.
void assembleCrouzeixRaviartMassMatrix(const MeshView& m, const double* faceAreas, Eigen::SparseMatrix<double>& M);

// Connection version on tangent vectors at edge midpoints, each edge's frame along e.halfedge().
// Same loop and weights; with ℓ_h, ℓ_a, ℓ_b the side lengths, cos θ = (ℓ_a² + ℓ_b² − ℓ_h²)/(2ℓ_aℓ_b),
// sin θ = 2A_f/(ℓ_aℓ_b), ρ = −cos θ + i sin θ, and s = +1 if h.next() and h.next().next() have
// the same orientation, else −1: L_aa += w, L_bb += w, L_ab += −w·ρ·s, L_ba += −w·conj(ρ)·s.
void assembleCrouzeixRaviartConnectionLaplacian(const MeshView& m, const double* halfedgeCotanWeights,
                                                const double* edgeLengths, const double* faceAreas,
                                                Eigen::SparseMatrix<std::complex<double>>& L);

} // namespace surface
} // namespace geometrycentral
