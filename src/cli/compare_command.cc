// willmore compare: every requested solver from the same start, side by
// side, with one table, one JSON file and two plots.
#include <glog/logging.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "command_registry.h"
#include "common_flags.h"
#include "json_writer.h"
#include "python_plots.h"
#include "selection_flags.h"
#include "solve_flags.h"
#include "willmore/atomic_file.h"
#include "willmore/solver_comparison.h"
#include "willmore/topology.h"

WILLMORE_FLAG(string, solvers,
              "newton,preconditioned-lbfgs,preconditioned-ncg,semi-implicit,"
              "backward-euler,lm,"
              "dogleg,lbfgs,ncg,steepest,"
              "gradient-lbfgs,gradient-ncg",
              kCompareCommand,
              "Comma-separated solvers (any --solver name, and "
              "backward-euler); bfgs is dense, so not in the default.");
WILLMORE_FLAG(string, residuals, "chord", kCompareCommand,
              "Comma-separated residual forms (chord, scalar, "
              "gradient) for the Ceres solvers and backward Euler; gradient "
              "runs lm and dogleg only.");
WILLMORE_PATH_FLAG(out_dir, "", kCompareCommand,
                   "Folder for compare.json, compare.md, compare.png and "
                   "iterations.png (created if its parent exists).");
WILLMORE_FLAG(double, run_time, 30, kCompareCommand,
              "Time cap per run in seconds when --max_time is not "
              "given.");

namespace willmore {
namespace cli {
namespace {

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

std::vector<ComparisonRunSpec> RunsFromFlags() {
  std::vector<ResidualForm> residuals;
  for (const std::string& name : SplitList(FLAGS_residuals)) {
    ResidualForm form;
    if (!ParseResidualForm(name, &form)) {
      throw UsageError("--residuals: 'chord', 'scalar' or 'gradient', not '" +
                       name + "'");
    }
    residuals.push_back(form);
  }
  if (residuals.empty()) throw UsageError("--residuals is empty");
  const std::vector<std::string> known = ComparisonSolverNames();
  std::vector<ComparisonRunSpec> runs;
  for (const std::string& name : SplitList(FLAGS_solvers)) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw UsageError("--solvers: unknown solver '" + name + "' (one of " +
                       list + ")");
    }
    SolverKind kind;
    const bool uses_residual =
        name == "backward-euler" ||
        (ParseSolver(name, &kind) && IsCeresProblemSolver(kind));
    if (!uses_residual) {
      runs.push_back({name, ResidualForm::kChord, false});
      continue;
    }
    for (ResidualForm form : residuals) {
      // The gradient equations are for the trust region's static solves.
      if (form == ResidualForm::kGradient &&
          !(ParseSolver(name, &kind) && IsTrustRegionSolver(kind)))
        continue;
      runs.push_back({name, form, true});
    }
  }
  if (runs.empty()) throw UsageError("--solvers is empty");
  return runs;
}

std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

std::string Residual(const ComparisonRunSpec& spec) {
  return spec.uses_residual ? ResidualFormName(spec.residual) : "-";
}

void WriteJson(const std::string& path, const TriangleMesh& mesh,
               double initial_W, double target_W,
               const std::vector<ComparisonRun>& runs) {
  JsonWriter json(1);
  json.BeginObject();
  json.Key("input").String(FLAGS_input);
  json.Key("vertices").Integer(mesh.num_vertices());
  json.Key("initial_W").Number(initial_W);
  json.Key("target_W").Number(target_W);
  json.Key("runs").BeginArray();
  for (const ComparisonRun& run : runs) {
    const SolveSummary& s = run.summary;
    json.BeginObject();
    json.Key("solver").String(run.spec.name);
    json.Key("residual").String(Residual(run.spec));
    json.Key("final_W").Number(s.final_W);
    json.Key("iterations").Integer(static_cast<long long>(s.trace.size()) - 1);
    json.Key("residual_evaluations").Integer(s.residual_evaluations);
    json.Key("jacobian_evaluations").Integer(s.jacobian_evaluations);
    json.Key("evaluation_time").Number(s.evaluation_time);
    json.Key("linear_solver_time").Number(s.linear_solver_time);
    json.Key("total_time").Number(s.total_time);
    json.Key("time_to_target").Number(run.time_to_target);
    json.Key("termination").String(ToString(s.termination));
    json.Key("message").String(s.message);
    json.Key("restored_best_iterate").Bool(s.restored_best_iterate);
    WriteStages(s.stages, &json);
    json.Key("trace");
    WriteTrace(s.trace, &json);
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  WriteFileAtomically(path, json.text() + "\n");
}

void WriteMarkdown(const std::string& path, const TriangleMesh& mesh,
                   double initial_W, double target_W,
                   const std::vector<ComparisonRun>& runs) {
  std::ostringstream md;
  md << "# willmore compare: " << FLAGS_input << "\n\n"
     << mesh.num_vertices() << " vertices, W0 = " << initial_W
     << (target_W > 0 ? ", target W = " + FormatNumber(target_W) : "")
     << ". W is recomputed from the positions of each run's best iterate.\n\n"
     << "| solver | residual | final W | iterations | residual evaluations | "
        "Jacobian evaluations | linear solver (s) | total (s) | to target "
        "(s) | termination |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  for (const ComparisonRun& run : runs) {
    const SolveSummary& s = run.summary;
    char reached[32] = "-";
    if (run.time_to_target >= 0)
      std::snprintf(reached, sizeof(reached), "%.3f", run.time_to_target);
    std::snprintf(line, sizeof(line),
                  "| %s | %s | %.6g | %d | %d | %d | %.3f | %.3f | %s | %s |\n",
                  run.spec.name.c_str(), Residual(run.spec).c_str(), s.final_W,
                  static_cast<int>(s.trace.size()) - 1, s.residual_evaluations,
                  s.jacobian_evaluations, s.linear_solver_time, s.total_time,
                  reached, ToString(s.termination).c_str());
    md << line;
  }
  md << "\nMessages:\n\n";
  for (const ComparisonRun& run : runs) {
    md << "- " << run.spec.name << " / " << Residual(run.spec) << ": "
       << (run.summary.message.empty() ? "-" : run.summary.message) << "\n";
  }
  WriteFileAtomically(path, md.str());
}

}  // namespace

int RunCompareCommand() {
  if (FLAGS_out_dir.empty()) throw UsageError("--out_dir is required");
  const std::vector<ComparisonRunSpec> specs = RunsFromFlags();
  if (!(FLAGS_relative_dt > 0)) throw UsageError("--relative_dt must be > 0");
  if (!(FLAGS_run_time > 0)) throw UsageError("--run_time must be > 0");
  SolverOptions options = SolverOptionsFromFlags("semi-implicit");
  options.relative_initial_dt = FLAGS_relative_dt;
  StoppingRules rules = StoppingRulesFromFlags(FLAGS_max_iterations);
  if (FLAGS_max_time == 0) rules.max_time_seconds = FLAGS_run_time;
  CheckSelectionFlags();
  if (FLAGS_fixed_rings < 0) throw UsageError("--fixed_rings must be >= 0");
  CheckMatplotlib("compare");
  struct stat info;
  if (stat(FLAGS_out_dir.c_str(), &info) != 0) {
    if (mkdir(FLAGS_out_dir.c_str(), 0755) != 0) {
      throw UsageError("--out_dir=" + FLAGS_out_dir +
                       ": cannot create it (does its parent exist?)");
    }
  } else if (!S_ISDIR(info.st_mode)) {
    throw UsageError("--out_dir=" + FLAGS_out_dir + " is not a folder");
  }
  MeshRepairReport repair;
  const TriangleMesh input = LoadInputMesh(&repair);
  const MeshTopology topology = BuildTopology(input);
  EnergyOptions energy_options = EnergyOptionsFromFlags();
  energy_options.num_threads = FLAGS_num_threads;
  CheckFreeLoops(energy_options, topology.num_boundary_loops());
  const WillmoreEnergy energy(topology, energy_options);
  const std::vector<char> fixed =
      FixedVerticesFromFlags(input, topology, energy_options);
  if (std::count(fixed.begin(), fixed.end(), 0) == 0) {
    throw UsageError(FLAGS_input + ": no vertex is free to move");
  }
  InstallInterruptHandlers();
  const double initial_W = energy.Evaluate(input.positions);
  std::vector<ComparisonRun> runs;
  for (const ComparisonRunSpec& spec : specs) {
    LOG(INFO) << "run " << runs.size() + 1 << "/" << specs.size() << ": "
              << spec.name << " " << Residual(spec);
    ComparisonRun run;
    Eigen::Matrix3Xd result;
    RunComparison(energy, fixed, input.positions, options, rules, spec, &run,
                  &result);
    runs.push_back(run);
    if (InterruptFlag()->load()) break;
  }
  const double target_W = FLAGS_target_W;
  WriteJson(FLAGS_out_dir + "/compare.json", input, initial_W, target_W, runs);
  WriteMarkdown(FLAGS_out_dir + "/compare.md", input, initial_W, target_W,
                runs);
  PlotComparison(FLAGS_out_dir);
  std::cout << "{\"out_dir\":" << JsonQuote(FLAGS_out_dir)
            << ",\"runs\":" << runs.size() << "}" << std::endl;
  return InterruptFlag()->load() ? 130 : 0;
}

}  // namespace cli
}  // namespace willmore
