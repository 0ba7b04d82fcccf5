// The smoothers that mesh denoising is measured against
// (tools/denoise_benchmark): small free functions over a mesh's positions
// and triangles, each with the parameters its paper sweeps.  Fixed vertices
// (fixed[v] != 0; `fixed` may be empty) stay where they are.
#ifndef WILLMORE_CLASSICAL_SMOOTHING_H_
#define WILLMORE_CLASSICAL_SMOOTHING_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace willmore {

// Taubin, "A signal processing approach to fair surface design" (SIGGRAPH
// 1995): `iterations` pairs of umbrella steps x += lambda U(x), then
// x += mu U(x), with U(x)_v = (mean of the neighbours) - x_v and
// mu < -lambda < 0, a low-pass filter that does not shrink the pass band.
void TaubinSmooth(const Eigen::Matrix3Xi& triangles, double lambda, double mu,
                  int iterations, const std::vector<char>& fixed,
                  Eigen::Matrix3Xd* positions);

// Zheng, Fu, Au and Tai, "Bilateral Normal Filtering for Mesh Denoising"
// (IEEE TVCG 2011), the local iterative scheme:
//  1. `normal_iterations` times, each face normal becomes the normalised
//     sum over the faces sharing a vertex with it of
//       A_j exp(-|c_i - c_j|^2 / (2 sigma_c^2)) exp(-|n_i - n_j|^2 /
//       (2 sigma_s^2)) n_j,
//     with sigma_c the mean distance between the centroids of faces that
//     share an edge;
//  2. `vertex_iterations` times, each vertex moves to fit the filtered
//     normals: x_v += (1 / |F_v|) sum_{f at v} n_f <n_f, c_f - x_v>
//     (Sun, Rosin, Martin and Langbein, IEEE TVCG 2007).
void BilateralNormalFilter(const Eigen::Matrix3Xi& triangles, double sigma_s,
                           int normal_iterations, int vertex_iterations,
                           const std::vector<char>& fixed,
                           Eigen::Matrix3Xd* positions);

// Bi-Laplacian fairing of the free vertices (fixed[v] == 0), what CGAL's
// Polygon_mesh_processing::fair does: the free vertices solve
// L(L(x)) = 0 with everything else held, where
//   cotan:   L(x)_v = (1 / (2 A_v)) sum_w (cot alpha + cot beta) (x_w - x_v),
//            A_v the barycentric vertex area (CGAL's default weighting,
//            cotangents with vertex areas, computed at the given positions);
//   uniform: L(x)_v = (1 / deg v) sum_w (x_w - x_v).
// The free rows are solved in the symmetric form (S M^-1 S)_ff, S the
// cotangent or graph Laplacian and M the areas or degrees, by a sparse
// LDL^T.  Returns false (positions unchanged) if the system is singular,
// as where a free part has no held vertex next to it.
enum class LaplacianWeights { kCotangent, kUniform };
// Parses "cotan" or "uniform"; false otherwise.
bool ParseLaplacianWeights(const std::string& text, LaplacianWeights* weights);
// "cotan" or "uniform", as ParseLaplacianWeights reads them.
std::string ToString(LaplacianWeights weights);
bool BiLaplacianFair(const Eigen::Matrix3Xi& triangles,
                     const std::vector<char>& fixed, LaplacianWeights weights,
                     Eigen::Matrix3Xd* positions);

}  // namespace willmore

#endif  // WILLMORE_CLASSICAL_SMOOTHING_H_
