// Denoising measured against the truth: clean meshes, noise of a known
// size and seed, and every denoiser's distance back to the clean surface,
// beside the smoothers people use, each at its best setting of a sweep.
//
//   build/tools/denoise_benchmark [--cases=spot,bob_small,...]
//       [--noise=normal:0.1,normal:0.2,normal:0.3,isotropic:0.2]
//       [--meshes=../shared/meshes] [--json=FILE] [--scales=0.6]
//       [--speed] [--speed_sizes=10000,100000,1000000]
//
// Noise, with h the clean mesh's median edge length and seed --seed:
//   normal:a     every vertex moves along its (area-weighted) normal by a
//                Gaussian of standard deviation a h;
//   isotropic:a  every coordinate of every vertex moves by such a Gaussian.
// Measures, against the clean mesh (same connectivity):
//   d->truth     mean / max distance of the result's vertices to the clean
//                surface, in h;
//   truth->d     mean / max distance of the clean vertices to the result;
//   normals      mean angle between the result's and the truth's face
//                normals, in degrees;
//   volume       change of enclosed volume from the noisy input (closed
//                meshes);
//   min angle    smallest triangle angle, degrees; flips: faces whose normal
//                points against the truth's;
//   time         of the denoising call alone.
// Baselines, each the best (lowest mean d->truth) of its sweep, named in the
// setting column: Taubin lambda/mu = 0.5/-0.53 for 2-50 iterations,
// implicit mean-curvature flow (one backward-Euler step of dt = 0.1-2 h^2),
// bilateral normal filtering (Zheng et al. 2011; sigma_s 0.2-0.5, 5-20
// normal iterations, 20 vertex iterations).  "willmore" is the `denoise`
// default (willmore/denoise.h); --scales adds rows at other settings, and
// --write_dir writes every input and result as OFF.
// --speed times the default on noisy tori of the given vertex counts (with
// the options "with --scales", whose defaults are the default's).
#include <gflags/gflags.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../src/cli/allocator_tuning.h"
#include "json_writer.h"
#include "willmore/atomic_file.h"
#include "willmore/classical_smoothing.h"
#include "willmore/denoise.h"
#include "willmore/mean_curvature_flow.h"
#include "willmore/mesh_distance.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"

DEFINE_string(cases,
              "spot,bob_small,elephant,double-torus,torus,camel-head,"
              "hemisphere,icosphere",
              "comma-separated meshes of --meshes (without extension), or "
              "icosphere (Icosphere(4), the unit sphere)");
DEFINE_string(noise, "normal:0.1,normal:0.2,normal:0.3,isotropic:0.2",
              "comma-separated kind:amplitude, amplitude in median edges");
DEFINE_string(meshes, "../shared/meshes", "folder of the shared meshes");
DEFINE_string(json, "", "also write every row here as JSON");
DEFINE_string(scales, "",
              "extra Willmore rows at these scales (DenoiseOptions::scale; 0 "
              "is the discrepancy principle), with the options below");
DEFINE_string(steps, "", "with --scales: at each of these step counts");
// The flags "with --scales" start at the library's defaults, read from
// DenoiseOptions so that they cannot drift apart.
namespace {
const willmore::DenoiseOptions kLibraryDefaults;
}  // namespace
DEFINE_double(discrepancy, kLibraryDefaults.discrepancy,
              "with --scales: DenoiseOptions::discrepancy");
DEFINE_int32(max_iterations, kLibraryDefaults.max_iterations,
             "with --scales: DenoiseOptions::max_iterations");
DEFINE_double(function_tolerance, kLibraryDefaults.function_tolerance,
              "with --scales: DenoiseOptions::function_tolerance");
DEFINE_double(first_step, kLibraryDefaults.first_step,
              "with --scales: DenoiseOptions::first_step");
DEFINE_bool(flow, kLibraryDefaults.flow, "with --scales: DenoiseOptions::flow");
DEFINE_double(tangential_stiffness, kLibraryDefaults.tangential_stiffness,
              "with --scales: DenoiseOptions::tangential_stiffness (inf: "
              "along the normals only)");
DEFINE_bool(flip_edges, kLibraryDefaults.flip_edges,
            "with --scales: DenoiseOptions::flip_edges");
DEFINE_double(flip_tolerance, kLibraryDefaults.flip_tolerance,
              "with --scales: DenoiseOptions::flip_tolerance (radians)");
DEFINE_int32(flip_smoothing, kLibraryDefaults.flip_smoothing,
             "with --scales: DenoiseOptions::flip_smoothing");
DEFINE_int32(lbfgs_rank, kLibraryDefaults.lbfgs_rank,
             "with --scales: DenoiseOptions::lbfgs_rank");
DEFINE_double(orientation_floor, kLibraryDefaults.orientation_floor,
              "with --scales: DenoiseOptions::orientation_floor");
DEFINE_double(orientation_weight, kLibraryDefaults.orientation_weight,
              "with --scales: DenoiseOptions::orientation_weight");
DEFINE_int32(input_relaxation, kLibraryDefaults.input_relaxation_steps,
             "with --scales: DenoiseOptions::input_relaxation_steps");
DEFINE_bool(baselines, true, "run the baselines' sweeps");
DEFINE_bool(variants, false,
            "extra Willmore rows: fixed time in 1, 4 and 8 steps (flowing "
            "or anchored to the input), and free (not normal) motion");
DEFINE_int32(seed, 3, "noise seed");
DEFINE_int32(num_threads, 1, "threads for the energy");
DEFINE_double(kink_radius, 0,
              "EnergyOptions::kink_radius of the Willmore rows");
DEFINE_string(write_dir, "", "write the noisy input and each result here");
DEFINE_bool(speed, false,
            "time the default (or the options \"with --scales\") on large "
            "noisy tori instead");
DEFINE_string(speed_sizes, "10000,100000,1000000",
              "vertex counts of the tori for --speed (multiples of 100)");

namespace willmore {
namespace {

// The denoiser's options from the flags "with --scales" (whose defaults
// are the library's), the scale and step count left at their defaults.
DenoiseOptions OptionsFromFlags() {
  DenoiseOptions options;
  options.discrepancy = FLAGS_discrepancy;
  options.tangential_stiffness = FLAGS_tangential_stiffness;
  options.max_iterations = FLAGS_max_iterations;
  options.function_tolerance = FLAGS_function_tolerance;
  options.first_step = FLAGS_first_step;
  options.flow = FLAGS_flow;
  options.flip_edges = FLAGS_flip_edges;
  options.flip_tolerance = FLAGS_flip_tolerance;
  options.flip_smoothing = FLAGS_flip_smoothing;
  options.lbfgs_rank = FLAGS_lbfgs_rank;
  options.orientation_floor = FLAGS_orientation_floor;
  options.orientation_weight = FLAGS_orientation_weight;
  options.input_relaxation_steps = FLAGS_input_relaxation;
  return options;
}

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ',')) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

// Moves `mesh` by the noise `kind` of standard deviation sigma.
void AddNoise(const std::string& kind, double sigma, unsigned seed,
              TriangleMesh* mesh) {
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian(0, sigma);
  const Eigen::Matrix3Xd normals =
      VertexNormals(mesh->positions, mesh->triangles);
  for (int v = 0; v < mesh->num_vertices(); ++v) {
    if (kind == "normal") {
      mesh->positions.col(v) += gaussian(random) * normals.col(v);
    } else {
      for (int c = 0; c < 3; ++c) mesh->positions(c, v) += gaussian(random);
    }
  }
}

Eigen::Matrix3Xd FaceNormals(const Eigen::Matrix3Xd& x,
                             const Eigen::Matrix3Xi& t) {
  Eigen::Matrix3Xd n(3, t.cols());
  for (int f = 0; f < t.cols(); ++f) {
    const Eigen::Vector3d a = x.col(t(0, f));
    n.col(f) = (x.col(t(1, f)) - a).cross(x.col(t(2, f)) - a).normalized();
  }
  return n;
}

struct Row {
  std::string mesh, noise, method, setting;
  double to_truth_mean = 0, to_truth_max = 0;
  double from_truth_mean = 0, from_truth_max = 0;
  double normal_degrees = 0;
  double volume_change = NAN;  // relative, closed meshes
  double min_angle = 0;
  int flips = 0;
  double seconds = 0;
  double setting_moved = 0;
};

class Judge {
 public:
  Judge(const TriangleMesh& truth, const TriangleMesh& noisy, double h)
      : truth_(truth),
        distance_(truth_),
        truth_normals_(FaceNormals(truth.positions, truth.triangles)),
        closed_(BuildTopology(truth).is_closed()),
        input_volume_(EnclosedVolume(noisy.positions, noisy.triangles)),
        h_(h) {}

  Row Measure(const Eigen::Matrix3Xd& x) const {
    Row row;
    const int n = static_cast<int>(x.cols());
    for (int v = 0; v < n; ++v) {
      const double d = distance_(x.col(v)) / h_;
      row.to_truth_mean += d / n;
      row.to_truth_max = std::max(row.to_truth_max, d);
    }
    TriangleMesh result = truth_;
    result.positions = x;
    const SurfaceDistance back(result);
    for (int v = 0; v < n; ++v) {
      const double d = back(truth_.positions.col(v)) / h_;
      row.from_truth_mean += d / n;
      row.from_truth_max = std::max(row.from_truth_max, d);
    }
    const Eigen::Matrix3Xd normals = FaceNormals(x, truth_.triangles);
    const int m = static_cast<int>(normals.cols());
    for (int f = 0; f < m; ++f) {
      const double cosine = normals.col(f).dot(truth_normals_.col(f));
      const double sine = normals.col(f).cross(truth_normals_.col(f)).norm();
      row.normal_degrees += std::atan2(sine, cosine) * 180 / M_PI / m;
      row.flips += cosine < 0;
    }
    if (closed_) {
      row.volume_change =
          EnclosedVolume(x, truth_.triangles) / input_volume_ - 1;
    }
    row.min_angle = SmallestTriangleAngle(x, truth_.triangles) * 180 / M_PI;
    return row;
  }

 private:
  const TriangleMesh& truth_;
  SurfaceDistance distance_;
  Eigen::Matrix3Xd truth_normals_;
  bool closed_;
  double input_volume_;
  double h_;
};

void PrintHeader() {
  std::printf(
      "| mesh | noise | method | setting | d->truth mean / max (h) | "
      "truth->d mean / max (h) | normals (deg) | volume | min angle (deg) | "
      "flips | time (s) |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
}

void Print(const Row& r) {
  char volume[32] = "-";
  if (!std::isnan(r.volume_change))
    std::snprintf(volume, sizeof(volume), "%+.3f%%", 100 * r.volume_change);
  std::printf(
      "| %s | %s | %s | %s (moved %.3f) | %.3f / %.3f | %.3f / %.3f | %.2f | "
      "%s | %.2f | "
      "%d | %.3f |\n",
      r.mesh.c_str(), r.noise.c_str(), r.method.c_str(), r.setting.c_str(),
      r.setting_moved, r.to_truth_mean, r.to_truth_max, r.from_truth_mean,
      r.from_truth_max, r.normal_degrees, volume, r.min_angle, r.flips,
      r.seconds);
  std::fflush(stdout);
}

TriangleMesh LoadCase(const std::string& name) {
  if (name == "icosphere") return Icosphere(4);
  for (const char* extension : {".off", ".obj", ".ply", ".stl"}) {
    const std::string path = FLAGS_meshes + "/" + name + extension;
    if (std::ifstream(path).good()) return ReadMesh(path);
  }
  throw std::runtime_error(FLAGS_meshes + "/" + name +
                           ": no such mesh (.off, .obj, .ply or .stl)");
}

// Denoises with the library's Denoise as the `denoise` command runs it:
// every boundary loop and the ring next to it held.
Eigen::Matrix3Xd WillmoreDenoise(const TriangleMesh& noisy,
                                 const DenoiseOptions& options,
                                 double* seconds) {
  const auto start = std::chrono::steady_clock::now();
  const MeshTopology topology = BuildTopology(noisy);
  EnergyOptions energy_options;
  energy_options.num_threads = FLAGS_num_threads;
  energy_options.kink_radius = FLAGS_kink_radius;
  const WillmoreEnergy energy(topology, energy_options);
  const std::vector<char> fixed =
      FixedVerticesFor(topology, energy_options, /*rings=*/1);
  Eigen::Matrix3Xd x = noisy.positions;
  StoppingRules rules;
  DenoiseOverFreeRegion(noisy, energy, energy_options, fixed, options, rules,
                        &x);
  *seconds = Seconds(start);
  return x;
}

// The fixed set of the baselines: the boundary loops (as for Willmore).
std::vector<char> BoundaryVertices(const TriangleMesh& mesh) {
  return FixedBoundaryVertices(BuildTopology(mesh), 0);
}

void RunCase(const std::string& name, const std::string& noise_spec,
             std::vector<Row>* rows) {
  const TriangleMesh truth = LoadCase(name);
  const double h =
      SummarizeEdgeLengths(truth.positions, truth.triangles).median;
  const size_t colon = noise_spec.find(':');
  const std::string kind = noise_spec.substr(0, colon);
  const double amplitude = std::stod(noise_spec.substr(colon + 1));
  TriangleMesh noisy = truth;
  AddNoise(kind, amplitude * h, FLAGS_seed, &noisy);
  const Judge judge(truth, noisy, h);
  auto add = [&](const std::string& method, const std::string& setting,
                 const Eigen::Matrix3Xd& x, double seconds) {
    Row row = judge.Measure(x);
    double rms = 0;
    for (int v = 0; v < x.cols(); ++v)
      rms += (x.col(v) - noisy.positions.col(v)).squaredNorm() / x.cols();
    row.setting_moved = std::sqrt(rms) / h;
    row.mesh = name;
    row.noise = noise_spec;
    row.method = method;
    row.setting = setting;
    row.seconds = seconds;
    Print(row);
    rows->push_back(row);
    if (!FLAGS_write_dir.empty()) {
      TriangleMesh out = truth;
      out.positions = x;
      std::string file = name + "-" + noise_spec + "-" + method + "-" +
                         std::to_string(rows->size()) + ".off";
      for (char& c : file) {
        if (c == ' ' || c == ':' || c == '(' || c == ')' || c == ',') c = '_';
      }
      WriteMesh(FLAGS_write_dir + "/" + file, out);
    }
  };
  add("noisy input", "-", noisy.positions, 0);
  const std::vector<char> boundary = BoundaryVertices(noisy);
  // Runs every setting and reports the best.
  auto sweep =
      [&](const std::string& method,
          const std::vector<
              std::pair<std::string, std::function<void(Eigen::Matrix3Xd*)>>>&
              settings) {
        Row best;
        best.to_truth_mean = INFINITY;
        Eigen::Matrix3Xd best_x;
        std::string best_setting;
        double best_seconds = 0;
        for (const auto& [setting, run] : settings) {
          Eigen::Matrix3Xd x = noisy.positions;
          const auto start = std::chrono::steady_clock::now();
          run(&x);
          const double seconds = Seconds(start);
          const Row row = judge.Measure(x);
          if (row.to_truth_mean < best.to_truth_mean) {
            best = row;
            best_x = x;
            best_setting = setting;
            best_seconds = seconds;
          }
        }
        add(method, best_setting, best_x, best_seconds);
      };
  if (FLAGS_baselines) {
    std::vector<std::pair<std::string, std::function<void(Eigen::Matrix3Xd*)>>>
        taubin, mcf, bilateral;
    for (int iterations : {2, 5, 10, 20, 50}) {
      taubin.emplace_back(std::to_string(iterations) + " its",
                          [&, iterations](Eigen::Matrix3Xd* x) {
                            TaubinSmooth(noisy.triangles, 0.5, -0.53,
                                         iterations, boundary, x);
                          });
    }
    for (double dt : {0.1, 0.2, 0.5, 1.0, 2.0}) {
      char label[32];
      std::snprintf(label, sizeof(label), "dt %g h^2", dt);
      mcf.emplace_back(label, [&, dt](Eigen::Matrix3Xd* x) {
        ImplicitMeanCurvatureStep(noisy.triangles, dt * h * h, boundary, x);
      });
    }
    for (double sigma_s : {0.2, 0.35, 0.5}) {
      for (int iterations : {5, 10, 20}) {
        char label[48];
        std::snprintf(label, sizeof(label), "sigma_s %g, %d its", sigma_s,
                      iterations);
        bilateral.emplace_back(
            label, [&, sigma_s, iterations](Eigen::Matrix3Xd* x) {
              BilateralNormalFilter(noisy.triangles, sigma_s, iterations, 20,
                                    boundary, x);
            });
      }
    }
    sweep("taubin", taubin);
    sweep("mean-curvature flow", mcf);
    sweep("bilateral normal", bilateral);
  }
  const DenoiseOptions defaults;
  double seconds = 0;
  Eigen::Matrix3Xd x = WillmoreDenoise(noisy, defaults, &seconds);
  char label[48];
  std::snprintf(label, sizeof(label), "default (scale %g)", defaults.scale);
  add("willmore", label, x, seconds);
  for (const std::string& scale : Split(FLAGS_scales)) {
    std::vector<std::string> steps = Split(FLAGS_steps);
    if (steps.empty()) steps.push_back(std::to_string(defaults.steps));
    for (const std::string& count : steps) {
      DenoiseOptions options = OptionsFromFlags();
      options.scale = std::stod(scale);
      options.steps = std::stoi(count);
      x = WillmoreDenoise(noisy, options, &seconds);
      add("willmore", "scale " + scale + ", " + count + " steps", x, seconds);
    }
  }
  if (FLAGS_variants) {
    DenoiseOptions options;
    for (int steps : {1, 4, 8}) {
      options.steps = steps;
      x = WillmoreDenoise(noisy, options, &seconds);
      add("willmore", std::to_string(steps) + " steps", x, seconds);
      options.flow = false;
      x = WillmoreDenoise(noisy, options, &seconds);
      add("willmore", std::to_string(steps) + " steps, anchored", x, seconds);
      options.flow = true;
    }
    options = DenoiseOptions();
    options.tangential_stiffness = 1;
    options.steps = 1;
    x = WillmoreDenoise(noisy, options, &seconds);
    add("willmore", "free motion", x, seconds);
  }
}

void RunSpeed() {
  std::printf(
      "| vertices | denoise (s) | us a vertex | steps | evaluations | "
      "noise / moved (h) | d->truth mean: noisy / result (h) | ending "
      "|\n|---|---|---|---|---|---|---|---|\n");
  for (const std::string& size : Split(FLAGS_speed_sizes)) {
    const int n = std::stoi(size);
    // A torus with R/r = 3 sampled on a grid of (n/100)x(100) vertices,
    // square cells: 100 around the axis for every n/100 around the tube.
    const int minor = static_cast<int>(std::lround(std::sqrt(n / 3.0)));
    const int major = n / minor;
    const TriangleMesh truth = TorusOfRevolution(3, 1, minor, major);
    const double h =
        SummarizeEdgeLengths(truth.positions, truth.triangles).median;
    TriangleMesh noisy = truth;
    AddNoise("normal", 0.2 * h, FLAGS_seed, &noisy);
    const MeshTopology topology = BuildTopology(noisy);
    EnergyOptions energy_options;
    energy_options.num_threads = FLAGS_num_threads;
    energy_options.kink_radius = FLAGS_kink_radius;
    const WillmoreEnergy energy(topology, energy_options);
    const std::vector<char> fixed(noisy.num_vertices(), 0);
    Eigen::Matrix3Xd x = noisy.positions;
    const auto start = std::chrono::steady_clock::now();
    const DenoiseSummary summary =
        DenoiseOverFreeRegion(noisy, energy, energy_options, fixed,
                              OptionsFromFlags(), StoppingRules(), &x);
    const double seconds = Seconds(start);
    // The exact torus is the truth: the distance to it in closed form.
    auto torus_distance = [](const Eigen::Vector3d& p) {
      const double rho = std::hypot(p.x(), p.y()) - 3;
      return std::abs(std::hypot(rho, p.z()) - 1);
    };
    double before = 0, after = 0;
    for (int v = 0; v < x.cols(); ++v) {
      before += torus_distance(noisy.positions.col(v)) / h / x.cols();
      after += torus_distance(x.col(v)) / h / x.cols();
    }
    std::printf(
        "| %d | %.3f | %.2f | %d | %d | %.3f / %.3f | %.3f / %.3f | %s |\n",
        noisy.num_vertices(), seconds, 1e6 * seconds / noisy.num_vertices(),
        summary.solves, summary.solve.jacobian_evaluations, summary.noise / h,
        summary.moved / h, before, after,
        ToString(summary.solve.termination).c_str());
    std::fflush(stdout);
  }
}

void WriteJson(const std::vector<Row>& rows) {
  JsonWriter json;
  json.BeginArray();
  for (const Row& r : rows) {
    json.BeginObject();
    json.Key("mesh").String(r.mesh);
    json.Key("noise").String(r.noise);
    json.Key("method").String(r.method);
    json.Key("setting").String(r.setting);
    json.Key("to_truth_mean").Number(r.to_truth_mean);
    json.Key("to_truth_max").Number(r.to_truth_max);
    json.Key("from_truth_mean").Number(r.from_truth_mean);
    json.Key("from_truth_max").Number(r.from_truth_max);
    json.Key("normal_degrees").Number(r.normal_degrees);
    json.Key("volume_change").Number(r.volume_change);
    json.Key("min_angle_degrees").Number(r.min_angle);
    json.Key("flips").Integer(r.flips);
    json.Key("seconds").Number(r.seconds);
    json.EndObject();
  }
  json.EndArray();
  WriteFileAtomically(FLAGS_json, json.text() + "\n");
}

}  // namespace
}  // namespace willmore

int main(int argc, char** argv) {
  willmore::RestartWithHugePages(argv);  // before gflags removes the flags
  gflags::SetUsageMessage(
      "denoising against the truth, beside Taubin, "
      "mean-curvature flow and bilateral normal filtering");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  willmore::KeepLargeAllocationsOnTheHeap();
  try {
    if (FLAGS_speed) {
      willmore::RunSpeed();
      return 0;
    }
    std::vector<willmore::Row> rows;
    willmore::PrintHeader();
    for (const std::string& name : willmore::Split(FLAGS_cases)) {
      for (const std::string& noise : willmore::Split(FLAGS_noise))
        willmore::RunCase(name, noise, &rows);
    }
    if (!FLAGS_json.empty()) willmore::WriteJson(rows);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "denoise_benchmark: %s\n", e.what());
    return 1;
  }
  return 0;
}
