// Timings and outcomes of the restoration issue's examples, as a table.
//
//   build/tools/restoration_benchmark [--cases=shark,elephant,sphere,bunny]
//                                     [--meshes=../shared/meshes]
//
// shark     fill the 4 holes of mech-holes-shark.off (target: 2 s)
// elephant  fill the 106 holes of elephant-with-holes.off, distances of the
//           patches to elephant.off
// sphere    denoise sphere-noisy.obj by 100 adaptive steps with the
//           preconditioned gradient flow (denoise's former default) and the
//           semi-implicit one, and implicit mean-curvature flow (cotan
//           Laplacian, dt = 1e-4) run until W is down to 0.1%: the change
//           of enclosed volume
// bunny     denoise stanford-bunny-zipper.obj, 100 steps (target: 5 s), with
//           both integrators: W, time, and the change of its size, with
//           both integrators: W, time, and the change of its size
//
// patches   restore noisy and scarred patches of camel-head, spot, the
//           elephant and the bunny, beside the bi-Laplacian fair of the
//           same region
// large_holes  the triangulation of 250-, 1000- and 4000-edge holes
// scaling   the same three holes filled in noisy tori of 10k and 1M
//           vertices (--scaling_sizes): the fairing's time should follow
//           the holes, not the mesh
//
// Times are of the library calls (reading the mesh excluded).
#include <gflags/gflags.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "../src/cli/allocator_tuning.h"
#include "willmore/classical_smoothing.h"
#include "willmore/denoise.h"
#include "willmore/fill_holes.h"
#include "willmore/flow.h"
#include "willmore/hole_filling.h"
#include "willmore/mean_curvature_flow.h"
#include "willmore/mesh_distance.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/restoration.h"
#include "willmore/shapes.h"
#include "willmore/solve_region.h"
#include "willmore/vertex_constraints.h"

DEFINE_string(cases, "shark,elephant,sphere,bunny", "comma-separated cases");
DEFINE_string(meshes, "../shared/meshes", "folder of the shared meshes");
DEFINE_bool(fill_along_normals, false,
            "shark, elephant: fair along the normals (FillOptions)");
DEFINE_double(patch_radius, 0.07,
              "patches: the free sphere's radius, a fraction of the diagonal");
DEFINE_int32(patch_seed, 0,
             "patches: 0 for the fixed centre vertices the choice rules "
             "were tuned on; N > 0 draws each mesh's centre vertex with seed "
             "N (cases the rules never saw)");
DEFINE_bool(all_candidates, false,
            "patches: also a row for each of RestorationCandidates() as "
            "restore would give it if chosen, for judging choice rules");
DEFINE_int32(validation_patches, 4,
             "patches: RestorationOptions::validation_patches of the default");
DEFINE_string(scaling_sizes, "10000,1000000",
              "scaling: vertex counts of the tori the same three holes are "
              "cut into");

namespace willmore {
namespace {

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

void Row(const std::string& name, int vertices, double seconds, double w0,
         double w1, const std::string& notes) {
  std::printf("| %s | %d | %.3f | %.6g | %.6g | %s |\n", name.c_str(), vertices,
              seconds, w0, w1, notes.c_str());
}

void Fill(const std::string& name, const std::string& path,
          const std::string& truth_path) {
  const TriangleMesh mesh = ReadMesh(path);
  const MeshTopology topology = BuildTopology(mesh);
  std::vector<int> loops;
  for (int l = 0; l < topology.num_boundary_loops(); ++l) loops.push_back(l);
  FillOptions options;
  options.along_normals = FLAGS_fill_along_normals;
  const auto start = std::chrono::steady_clock::now();
  const FillResult result = FillHoles(mesh, topology, loops, options);
  const double seconds = Seconds(start);
  std::ostringstream notes;
  notes << loops.size() << " holes, "
        << result.mesh.num_vertices() - mesh.num_vertices()
        << " new vertices, triangulation " << result.triangulation_seconds
        << " s, " << result.fairing.termination;
  if (!truth_path.empty()) {
    const TriangleMesh truth = ReadMesh(truth_path);
    const SurfaceDistance distance(truth);
    const DistanceStatistics d = TriangleDistances(
        result.mesh, AddedTriangles(result.mesh, mesh), distance);
    const double diagonal = BoundingBoxDiagonal(truth.positions);
    notes << ", patch distance to truth mean " << d.mean / diagonal << " max "
          << d.max / diagonal << " of the diagonal";
  }
  Row(name, result.mesh.num_vertices(), seconds, result.fairing.initial_W,
      result.fairing.final_W, notes.str());
}

// 100 adaptive steps from dt = 1e-4 with every boundary loop and the ring
// next to it held: the `denoise` command's defaults, with `integrator`.
SolveSummary Denoise(const TriangleMesh& mesh, Integrator integrator,
                     Eigen::Matrix3Xd* x, double* seconds) {
  const MeshTopology topology = BuildTopology(mesh);
  const WillmoreEnergy energy(topology, EnergyOptions());
  const std::vector<char> fixed =
      FixedVerticesFor(topology, EnergyOptions(), 1);
  FlowOptions flow;
  flow.integrator = integrator;
  flow.dt = 1e-4;
  flow.adaptive_dt = true;
  StoppingRules rules;
  rules.max_iterations = 100;
  *x = mesh.positions;
  const auto start = std::chrono::steady_clock::now();
  const SolveSummary summary = Flow(energy, fixed, flow, rules, x);
  *seconds = Seconds(start);
  return summary;
}

// Both integrators on one mesh: W, time, and the change of the enclosed
// volume (closed meshes) or of the bounding-box diagonal (open ones).
void DenoiseRows(const std::string& name, const TriangleMesh& mesh) {
  const bool closed = BuildTopology(mesh).is_closed();
  for (Integrator integrator :
       {Integrator::kPreconditionedGradient, Integrator::kSemiImplicit}) {
    Eigen::Matrix3Xd x;
    double seconds = 0;
    const SolveSummary s = Denoise(mesh, integrator, &x, &seconds);
    std::ostringstream notes;
    notes << s.trace.size() - 1 << " steps, linear solves "
          << s.linear_solver_time << " s, ";
    if (closed) {
      const double volume = EnclosedVolume(mesh.positions, mesh.triangles);
      notes << "volume change "
            << 100 * (EnclosedVolume(x, mesh.triangles) - volume) / volume
            << "%";
    } else {
      const double size = BoundingBoxDiagonal(mesh.positions);
      notes << "size change " << 100 * (BoundingBoxDiagonal(x) - size) / size
            << "%";
    }
    Row(name + " denoise --integrator=" + IntegratorName(integrator),
        mesh.num_vertices(), seconds, s.initial_W, s.final_W, notes.str());
  }
}

void DenoiseSphere(const std::string& path) {
  const TriangleMesh mesh = ReadMesh(path);
  DenoiseRows("sphere-noisy", mesh);
  // Implicit mean-curvature flow until W is down to 0.1% of its start.
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const double initial_W = energy.Evaluate(mesh.positions);
  const double volume = EnclosedVolume(mesh.positions, mesh.triangles);
  Eigen::Matrix3Xd y = mesh.positions;
  int steps = 0;
  const auto start = std::chrono::steady_clock::now();
  while (energy.Evaluate(y) > 1e-3 * initial_W && steps < 2000 &&
         ImplicitMeanCurvatureStep(mesh.triangles, 1e-4, {}, &y)) {
    ++steps;
  }
  const double mcf_seconds = Seconds(start);
  std::ostringstream mcf;
  mcf << steps << " steps of dt 1e-4, volume change "
      << 100 * (EnclosedVolume(y, mesh.triangles) - volume) / volume << "%";
  Row("sphere-noisy mean-curvature flow", mesh.num_vertices(), mcf_seconds,
      initial_W, energy.Evaluate(y), mcf.str());
}

void DenoiseBunny(const std::string& path) {
  DenoiseRows("bunny", ReadMesh(path));
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

double SmallestAngleAt(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xi& t,
                       const std::vector<char>& fixed) {
  return SmallestTriangleAngle(x, t, fixed) * 180 / M_PI;
}

// How often the default restore came at least as close as the cotan fair.
struct PatchTally {
  int cases = 0;
  int at_least_as_close = 0;
  std::string losses;
};

// Restoring a damaged patch with a known truth: a free sphere of
// FLAGS_patch_radius of the diagonal around a vertex, the patch moved by
// noise along the normals (0.1 h, 0.3 h; h the median edge, seed 3) or by a
// smooth bump of 2 h (a scar).  Rows: the cotan and uniform bi-Laplacian
// fairs of the same region (what CGAL's PMP::fair does), the free-position
// minimisation (dogleg on the chord residual, the restore before
// 2026-12-15), `restore`'s default (the prior chosen on known patches,
// willmore/restoration.h) and two fixed priors, and `denoise` with the same
// selection as the command runs it; each with the mean and largest
// distance of the free vertices to the clean surface in h, the smallest
// angle of the triangles at free vertices, and the ending.
void RestorePatches(const std::string& name, const std::string& path,
                    int centre_vertex, PatchTally* tally) {
  const TriangleMesh truth = ReadMesh(path);
  if (FLAGS_patch_seed > 0) {
    std::mt19937 draw(FLAGS_patch_seed);
    centre_vertex =
        std::uniform_int_distribution<int>(0, truth.num_vertices() - 1)(draw);
  }
  const MeshTopology topology = BuildTopology(truth);
  const double h =
      SummarizeEdgeLengths(truth.positions, truth.triangles).median;
  const double radius =
      FLAGS_patch_radius * BoundingBoxDiagonal(truth.positions);
  const Eigen::Vector3d centre = truth.positions.col(centre_vertex);
  std::vector<char> fixed(truth.num_vertices(), 1);
  int num_free = 0;
  for (int v = 0; v < truth.num_vertices(); ++v) {
    if ((truth.positions.col(v) - centre).norm() <= radius &&
        !topology.is_boundary_vertex(v)) {
      fixed[v] = 0;
      ++num_free;
    }
  }
  const SurfaceDistance distance(truth);
  const Eigen::Matrix3Xd normals =
      VertexNormals(truth.positions, truth.triangles);
  std::printf("| %s | centre vertex %d | | | | | | |\n", name.c_str(),
              centre_vertex);
  for (const std::string damage : {"noise 0.1 h", "noise 0.3 h", "scar 2 h"}) {
    TriangleMesh damaged = truth;
    std::mt19937 random(3);
    std::normal_distribution<double> gaussian(0, 1);
    for (int v = 0; v < truth.num_vertices(); ++v) {
      if (fixed[v]) continue;
      double offset;
      if (damage == "scar 2 h") {
        const double r = (truth.positions.col(v) - centre).norm() / radius;
        offset = 2 * h * std::pow(1 - r * r, 2);
      } else {
        offset = (damage == "noise 0.1 h" ? 0.1 : 0.3) * h * gaussian(random);
      }
      damaged.positions.col(v) += offset * normals.col(v);
    }
    double fair_mean = 0, restore_mean = 0;
    // Prints a row and returns its mean distance.
    auto report = [&](const std::string& method, const Eigen::Matrix3Xd& x,
                      double seconds, const std::string& ending) {
      double mean = 0, largest = 0;
      for (int v = 0; v < x.cols(); ++v) {
        if (fixed[v]) continue;
        const double d = distance(x.col(v)) / h;
        mean += d / num_free;
        largest = std::max(largest, d);
      }
      std::printf(
          "| %s | %s | %d | %s | %.3f / %.3f | %.2f (input %.2f) | "
          "%.3f | %s |\n",
          name.c_str(), damage.c_str(), num_free, method.c_str(), mean, largest,
          SmallestAngleAt(x, truth.triangles, fixed),
          SmallestAngleAt(damaged.positions, truth.triangles, fixed), seconds,
          ending.c_str());
      std::fflush(stdout);
      return mean;
    };
    report("damaged", damaged.positions, 0, "-");
    for (const auto weights :
         {LaplacianWeights::kCotangent, LaplacianWeights::kUniform}) {
      Eigen::Matrix3Xd x = damaged.positions;
      const auto start = std::chrono::steady_clock::now();
      const bool ok = BiLaplacianFair(truth.triangles, fixed, weights, &x);
      const double mean = report(weights == LaplacianWeights::kCotangent
                                     ? "bi-Laplacian fair, cotan"
                                     : "bi-Laplacian fair, uniform",
                                 x, Seconds(start), ok ? "solved" : "singular");
      if (weights == LaplacianWeights::kCotangent) fair_mean = mean;
    }
    EnergyOptions energy_options;
    const WillmoreEnergy energy(topology, energy_options);
    SolverOptions solver;
    solver.solver = SolverKind::kDogleg;  // restore's auto choice
    StoppingRules rules;                  // restore's defaults
    Eigen::Matrix3Xd x = damaged.positions;
    const auto start = std::chrono::steady_clock::now();
    const SolveSummary summary = MinimizeOverFreeRegion(
        damaged, energy, energy_options, fixed, solver, rules, &x);
    report("W over free positions (dogleg; the former restore)", x,
           Seconds(start),
           ToString(summary.termination) + " after " +
               std::to_string(summary.trace.size() - 1) + ", W " +
               std::to_string(energy.Evaluate(x)));
    // The default (the prior chosen on known patches nearby), the former
    // one (the Willmore patch from the cotangent fair) and a finite flow
    // from the cotangent fair.
    RestorationOptions chosen, patch, finite;
    chosen.validation_patches = FLAGS_validation_patches;
    patch.choose_by_patches = finite.choose_by_patches = false;
    finite.scale = 3;
    for (const auto& [name, options] :
         {std::pair<const char*, RestorationOptions>{
              "willmore restore (the default: chosen on known patches)",
              chosen},
          {"restore --restore_choice=false (the Willmore patch from the "
           "cotan fair, the former default)",
           patch},
          {"restore --restore_choice=false --restore_scale=3", finite}}) {
      Eigen::Matrix3Xd y = damaged.positions;
      RestorationChoice choice;
      const auto begin = std::chrono::steady_clock::now();
      const SolveSummary along =
          RestoreAlongNormals(damaged, energy, energy_options, fixed, options,
                              StoppingRules(), &y, &choice);
      std::string ending =
          ToString(along.termination) + ", W " + std::to_string(along.final_W);
      if (choice.chosen >= 0) {
        ending += "; chose " + Describe(choice.candidates[choice.chosen]) +
                  " on " + std::to_string(choice.num_patches) +
                  " patches of depth " + std::to_string(choice.depth) + " (" +
                  DescribePatchErrors(choice) + " h)";
      }
      const double mean = report(name, y, Seconds(begin), ending);
      if (options.choose_by_patches) restore_mean = mean;  // the default
    }
    if (FLAGS_all_candidates) {
      for (const RestorationCandidate& candidate : RestorationCandidates()) {
        RestorationOptions options;
        options.choose_by_patches = false;
        options.start_weights = candidate.start_weights;
        options.scale = candidate.scale;
        Eigen::Matrix3Xd y = damaged.positions;
        const auto begin = std::chrono::steady_clock::now();
        const SolveSummary along =
            RestoreAlongNormals(damaged, energy, energy_options, fixed, options,
                                StoppingRules(), &y, nullptr);
        report("candidate: " + Describe(candidate), y, Seconds(begin),
               ToString(along.termination));
      }
    }
    // denoise with the same selection, as the command runs it (the noise
    // estimated in it, the solve over its region, the flow's triangles
    // flipped).
    Eigen::Matrix3Xd z = damaged.positions;
    const auto denoise_start = std::chrono::steady_clock::now();
    const DenoiseSummary denoised =
        DenoiseOverFreeRegion(damaged, energy, energy_options, fixed,
                              DenoiseOptions(), StoppingRules(), &z);
    char note[96];
    std::snprintf(note, sizeof(note), "%s, noise %.3f h",
                  ToString(denoised.solve.termination).c_str(),
                  denoised.noise / h);
    report("willmore denoise in the selection", z, Seconds(denoise_start),
           note);
    // Rounded as printed: a tie at three digits counts as at least as close.
    ++tally->cases;
    if (std::round(1000 * restore_mean) <= std::round(1000 * fair_mean)) {
      ++tally->at_least_as_close;
    } else {
      char loss[128];
      std::snprintf(loss, sizeof(loss), "%s%s %s (%.3f against %.3f h)",
                    tally->losses.empty() ? "" : ", ", name.c_str(),
                    damage.c_str(), restore_mean, fair_mean);
      tally->losses += loss;
    }
  }
}

// Liepa's triangulation of one circular hole of each size (the top of an
// open cylinder): loops above 60 edges are split by chords first.
void LargeHoles() {
  for (int n : {250, 1000, 4000}) {
    const TriangleMesh cylinder = OpenCylinder(n, 3);
    const MeshTopology topology = BuildTopology(cylinder);
    double largest = 0;
    const auto start = std::chrono::steady_clock::now();
    const auto triangles = TriangulateHole(cylinder, topology, 0, &largest);
    const double seconds = Seconds(start);
    std::printf(
        "| triangulate %d-edge hole | %d | %.3f | - | - | %zu triangles, "
        "largest dihedral %.4f |\n",
        n, cylinder.num_vertices(), seconds, triangles.size(), largest);
    std::fflush(stdout);
  }
}

// The same three holes (8 x 8 vertices of the grid, 36-edge loops) cut into
// noisy tori R/r = 3 of each size: the fill's cost should follow the holes.
void FillScaling() {
  std::stringstream sizes(FLAGS_scaling_sizes);
  std::string size;
  while (std::getline(sizes, size, ',')) {
    const int n = std::stoi(size);
    const int minor = static_cast<int>(std::lround(std::sqrt(n / 3.0)));
    const int major = n / minor;
    TriangleMesh torus = TorusOfRevolution(3, 1, minor, major);
    PerturbVertices(1e-3 / std::sqrt(n / 1e4), 7, &torus);
    // Vertex (a, b) is a * minor + b... whichever the layout, remove the
    // triangles with all corners in an 8 x 8 block of indices at three
    // places around the axis.
    std::vector<char> remove(torus.num_triangles(), 0);
    for (int hole = 0; hole < 3; ++hole) {
      const int first_major = hole * major / 3;
      for (int f = 0; f < torus.num_triangles(); ++f) {
        bool inside = true;
        for (int c = 0; c < 3; ++c) {
          const int v = torus.triangles(c, f);
          const int around = v / minor, tube = v % minor;
          inside = inside && around >= first_major &&
                   around < first_major + 8 && tube >= 2 && tube < 10;
        }
        if (inside) remove[f] = 1;
      }
    }
    const TriangleMesh holed = RemoveTriangles(torus, remove);
    const MeshTopology topology = BuildTopology(holed);
    std::vector<int> loops;
    for (int l = 0; l < topology.num_boundary_loops(); ++l) loops.push_back(l);
    // W's fairing itself (the choice on known patches, on by default,
    // may take the cotan fair, whose cost is a sparse solve): its time
    // should follow the holes.  The default follows in a row of its own.
    FillOptions w_fairing;
    w_fairing.choose_by_patches = false;
    const auto start = std::chrono::steady_clock::now();
    const FillResult result = FillHoles(holed, topology, loops, w_fairing);
    const double seconds = Seconds(start);
    const double fairing = result.fairing.trace.empty()
                               ? 0
                               : result.fairing.trace.back().wall_time;
    std::ostringstream notes;
    notes << loops.size() << " holes of " << topology.boundary_loops[0].size()
          << " edges, " << result.mesh.num_vertices() - holed.num_vertices()
          << " new vertices, triangulation " << result.triangulation_seconds
          << " s, fairing " << fairing << " s (first record at "
          << result.fairing.trace.front().wall_time << " s, "
          << result.fairing.trace.size() - 1 << " iterations, "
          << result.fairing.residual_evaluations << " evaluations, "
          << result.fairing.termination << ")";
    Row("scaling fill " + size, result.mesh.num_vertices(), seconds,
        result.fairing.initial_W, result.fairing.final_W, notes.str());
    const auto default_start = std::chrono::steady_clock::now();
    const FillResult chosen = FillHoles(holed, topology, loops, FillOptions());
    const double default_seconds = Seconds(default_start);
    Row("scaling fill " + size + " (default)", chosen.mesh.num_vertices(),
        default_seconds, chosen.fairing.initial_W, chosen.fairing.final_W,
        std::string(chosen.filled_by_fair ? "filled by the cotan fair"
                                          : "W kept") +
            ", after the triangulation " +
            std::to_string(default_seconds - chosen.triangulation_seconds) +
            " s");
  }
}

}  // namespace
}  // namespace willmore

int main(int argc, char** argv) {
  willmore::RestartWithHugePages(argv);  // before gflags removes the flags
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_patch_seed < 0) {
    std::fprintf(stderr,
                 "restoration_benchmark: --patch_seed=%d: must be 0 (the fixed "
                 "centres) or a positive seed\n",
                 FLAGS_patch_seed);
    return 1;
  }
  willmore::KeepLargeAllocationsOnTheHeap();
  std::printf(
      "| case | vertices | seconds | W before | W after | notes |\n"
      "|---|---|---|---|---|---|\n");
  std::stringstream cases(FLAGS_cases);
  std::string name;
  const std::string m = FLAGS_meshes + "/";
  try {
    while (std::getline(cases, name, ',')) {
      if (name == "shark") {
        willmore::Fill("shark fill", m + "mech-holes-shark.off", "");
      } else if (name == "elephant") {
        willmore::Fill("elephant fill", m + "elephant-with-holes.off",
                       m + "elephant.off");
      } else if (name == "sphere") {
        willmore::DenoiseSphere(m + "sphere-noisy.obj");
      } else if (name == "patches") {
        std::printf(
            "\n| mesh | damage | free vertices | method | distance to the "
            "truth mean / max (h) | smallest angle (deg) | seconds | ending "
            "|\n|---|---|---|---|---|---|---|---|\n");
        willmore::PatchTally tally;
        willmore::RestorePatches("camel-head", m + "camel-head.off", 3000,
                                 &tally);
        willmore::RestorePatches("spot", m + "spot.obj", 1000, &tally);
        willmore::RestorePatches("elephant", m + "elephant.off", 1200, &tally);
        willmore::RestorePatches("bunny", m + "stanford-bunny-zipper.obj",
                                 15000, &tally);
        std::printf(
            "\nwillmore restore at least as close as the cotan fair in %d of "
            "%d cases%s%s\n",
            tally.at_least_as_close, tally.cases,
            tally.losses.empty() ? "" : "; farther: ", tally.losses.c_str());
      } else if (name == "large_holes") {
        willmore::LargeHoles();
      } else if (name == "scaling") {
        willmore::FillScaling();
      } else if (name == "bunny") {
        willmore::DenoiseBunny(m + "stanford-bunny-zipper.obj");
      } else {
        std::fprintf(stderr, "restoration_benchmark: unknown case '%s'\n",
                     name.c_str());
        return 1;
      }
    }
  } catch (const willmore::InputError& error) {
    std::fprintf(stderr, "restoration_benchmark: %s\n", error.what());
    return 1;
  }
  return 0;
}
