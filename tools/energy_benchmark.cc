// Throughput of the fused energy-plus-gradient loop, in diamonds per second
// on one core.
//
//   build/tools/energy_benchmark
//
// The mesh is an icosphere of 8 subdivision levels (1,310,720 faces,
// 1,966,080 diamonds), perturbed so that no diamond is cocircular.
// BM_CeresProblemEvaluate runs the same energy through
// ceres::Problem::Evaluate, for comparison.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <vector>

#include "willmore/linearized_operator.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"
#include "willmore/willmore_hessian.h"
#include "willmore/willmore_problem.h"

namespace willmore {
namespace {

const TriangleMesh& Mesh(int levels) {
  static std::map<int, TriangleMesh> meshes;
  auto found = meshes.find(levels);
  if (found == meshes.end()) {
    TriangleMesh mesh = Icosphere(levels);
    PerturbVertices(0.2 * std::pow(0.5, levels), 1, &mesh);
    found = meshes.emplace(levels, std::move(mesh)).first;
  }
  return found->second;
}

void BM_EnergyAndGradient(benchmark::State& state) {
  const TriangleMesh& mesh = Mesh(static_cast<int>(state.range(0)));
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  Eigen::Matrix3Xd gradient(3, mesh.num_vertices());
  for (auto _ : state) {
    benchmark::DoNotOptimize(energy.Evaluate(mesh.positions, &gradient));
    benchmark::ClobberMemory();
  }
  const double diamonds = static_cast<double>(energy.diamond_terms().size());
  state.counters["faces"] = mesh.num_triangles();
  state.counters["diamonds_per_second"] = benchmark::Counter(
      diamonds, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EnergyAndGradient)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond);

// Both cores of the machine on the same loop (EnergyOptions::num_threads).
void BM_EnergyAndGradientTwoThreads(benchmark::State& state) {
  const TriangleMesh& mesh = Mesh(static_cast<int>(state.range(0)));
  EnergyOptions options;
  options.num_threads = 2;
  const WillmoreEnergy energy(BuildTopology(mesh), options);
  Eigen::Matrix3Xd gradient(3, mesh.num_vertices());
  for (auto _ : state) {
    benchmark::DoNotOptimize(energy.Evaluate(mesh.positions, &gradient));
  }
  state.counters["diamonds_per_second"] =
      benchmark::Counter(static_cast<double>(energy.diamond_terms().size()),
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EnergyAndGradientTwoThreads)
    ->Arg(6)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same mesh through ceres::Problem::Evaluate (cost and gradient, one
// thread): the per-diamond cost functors of willmore_problem.h, for each
// residual form.
void BM_CeresProblemEvaluate(benchmark::State& state) {
  const TriangleMesh& mesh = Mesh(static_cast<int>(state.range(0)));
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  Eigen::Matrix3Xd positions = mesh.positions;
  const ResidualForm form =
      state.range(1) == 0 ? ResidualForm::kChord : ResidualForm::kScalar;
  WillmoreProblem problem(energy, std::vector<char>(mesh.num_vertices(), 0),
                          form, &positions);
  ceres::Problem::EvaluateOptions options;
  options.num_threads = 1;
  double cost = 0;
  std::vector<double> gradient;
  for (auto _ : state) {
    problem.problem().Evaluate(options, &cost, nullptr, &gradient, nullptr);
    benchmark::DoNotOptimize(cost);
  }
  state.SetLabel(ResidualFormName(form));
  state.counters["diamonds_per_second"] =
      benchmark::Counter(static_cast<double>(energy.diamond_terms().size()),
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_CeresProblemEvaluate)
    ->Args({6, 0})
    ->Args({6, 1})
    ->Args({8, 0})
    ->Unit(benchmark::kMillisecond);

void BM_EnergyOnly(benchmark::State& state) {
  const TriangleMesh& mesh = Mesh(static_cast<int>(state.range(0)));
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  for (auto _ : state)
    benchmark::DoNotOptimize(energy.Evaluate(mesh.positions));
  state.counters["diamonds_per_second"] =
      benchmark::Counter(static_cast<double>(energy.diamond_terms().size()),
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EnergyOnly)->Arg(8)->Unit(benchmark::kMillisecond);

void BM_LinearizedOperator(benchmark::State& state) {
  const TriangleMesh& mesh = Mesh(static_cast<int>(state.range(0)));
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  for (auto _ : state)
    benchmark::DoNotOptimize(LinearizedOperator(energy, mesh.positions));
  state.counters["diamonds_per_second"] =
      benchmark::Counter(static_cast<double>(energy.diamond_terms().size()),
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LinearizedOperator)->Arg(6)->Unit(benchmark::kMillisecond);

// The exact Hessian (willmore_hessian.h), assembled into its 3 x 3 blocks
// (the pattern built once, outside the loop), and its product with a
// vector, which each conjugate-gradient iteration of Newton's method pays.
void BM_Hessian(benchmark::State& state) {
  const TriangleMesh& mesh = Mesh(static_cast<int>(state.range(0)));
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  WillmoreHessian hessian(energy);
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    hessian.Evaluate(mesh.positions, threads);
    benchmark::ClobberMemory();
  }
  state.counters["diamonds_per_second"] =
      benchmark::Counter(static_cast<double>(energy.diamond_terms().size()),
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Hessian)
    ->Args({4, 1})
    ->Args({6, 1})
    ->Args({6, 2})
    ->Unit(benchmark::kMillisecond);

void BM_HessianProduct(benchmark::State& state) {
  const TriangleMesh& mesh = Mesh(static_cast<int>(state.range(0)));
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  WillmoreHessian hessian(energy);
  hessian.Evaluate(mesh.positions);
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(hessian.size());
  Eigen::VectorXd y;
  for (auto _ : state) {
    hessian.Multiply(x, &y);
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_HessianProduct)->Arg(4)->Arg(6)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace willmore

BENCHMARK_MAIN();
