// Runs the real `willmore` executable, as a user or a script would.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "bad_meshes.h"
#include "test_util.h"
#include "willmore/mesh_distance.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"
#include "willmore/willmore_energy.h"

namespace willmore {
namespace {

struct Result {
  int status;
  std::string out;  // stdout
  std::string err;  // stderr
};

Result RunWillmore(const std::string& arguments, const std::string& folder) {
  const std::string err_path = folder + "/stderr.txt";
  const std::string command =
      std::string(WILLMORE_EXECUTABLE) + " " + arguments + " 2>" + err_path;
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  std::stringstream text;
  text << err.rdbuf();
  result.err = text.str();
  return result;
}

bool Exists(const std::string& path) {
  struct stat info;
  return stat(path.c_str(), &info) == 0;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing::MakeTemporaryFolder();
    WriteMesh(folder_ + "/ico.obj", Icosahedron());
    WriteMesh(folder_ + "/hexagon.off", RegularPolygonFan(6));
  }
  std::string folder_;
};

TEST_F(CliTest, EnergyPrintsTheContractKeys) {
  const Result r =
      RunWillmore("energy --input=" + folder_ + "/ico.obj", folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key :
       {"\"input\":", "\"vertices\":12", "\"faces\":20",
        "\"interior_edges\":30", "\"boundary_edges\":0", "\"boundary_loops\":0",
        "\"boundary\":\"none\"", "\"W\":", "\"W_bobenko\":", "\"min_beta\":",
        "\"cocircular_edges\":0", "\"shortest_edge\":", "\"median_edge\":"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  // Exactly one line of JSON.
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
}

// The number after "key": in a one-line JSON object (NaN if absent).
double JsonNumber(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return NAN;
  return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

// The values, not only the keys: an icosahedron split twice flat has
// W = 4 pi (2^2 - 1) = 12 pi (the closed form), W_bobenko is half of it,
// and min_beta and the counts agree with the library.
TEST_F(CliTest, EnergyValuesMatchTheClosedFormAndTheLibrary) {
  const TriangleMesh mesh = SubdividedIcosahedron(2);
  WriteMesh(folder_ + "/ico2.obj", mesh);
  const Result r =
      RunWillmore("energy --input=" + folder_ + "/ico2.obj", folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(JsonNumber(r.out, "W"), 12 * M_PI, 1e-12 * 12 * M_PI) << r.out;
  EXPECT_NEAR(JsonNumber(r.out, "W_bobenko"), 6 * M_PI, 1e-12 * 6 * M_PI);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const EnergyStatistics statistics = energy.Statistics(mesh.positions);
  EXPECT_NEAR(JsonNumber(r.out, "min_beta"), statistics.min_beta,
              1e-15 + 1e-12 * statistics.min_beta);
  EXPECT_EQ(JsonNumber(r.out, "vertices"), mesh.num_vertices());
  EXPECT_EQ(JsonNumber(r.out, "faces"), mesh.num_triangles());
  EXPECT_EQ(JsonNumber(r.out, "interior_edges"), 3 * mesh.num_triangles() / 2);
}

TEST_F(CliTest, EnergyBoundaryModesAndPerVertexFile) {
  const std::string ply = folder_ + "/w.ply";
  const Result r =
      RunWillmore("energy --input=" + folder_ +
                      "/hexagon.off --boundary=free --per_vertex=" + ply,
                  folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"boundary\":\"free\""), std::string::npos);
  EXPECT_NE(r.out.find("\"boundary_loops\":1"), std::string::npos);
  const TriangleMesh back = ReadMesh(ply);
  EXPECT_EQ(back.num_vertices(), 7);
  ASSERT_EQ(back.vertex_properties.count("quality"), 1u);
  EXPECT_EQ(back.vertex_properties.count("gauss_curvature"), 1u);
  // The quality is W_v of the free-boundary energy, vertex by vertex, and
  // its sum with the infinite vertex's is the printed W.
  EnergyOptions free_options;
  free_options.boundary = BoundaryMode::kFree;
  const TriangleMesh hexagon = RegularPolygonFan(6);
  const WillmoreEnergy free_energy(BuildTopology(hexagon), free_options);
  const Eigen::VectorXd w = free_energy.VertexEnergies(hexagon.positions);
  const Eigen::VectorXd& quality = back.vertex_properties.at("quality");
  ASSERT_EQ(quality.size(), w.size());
  for (int v = 0; v < w.size(); ++v)
    EXPECT_NEAR(quality[v], w[v], 1e-6 * (1 + std::abs(w[v]))) << v;
  EXPECT_NEAR(
      JsonNumber(r.out, "W"),
      w.sum() + free_energy.InfiniteVertexEnergies(hexagon.positions).sum(),
      1e-9);
  const Result fixed =
      RunWillmore("energy --input=" + folder_ + "/hexagon.off", folder_);
  EXPECT_NE(fixed.out.find("\"boundary\":\"fixed\""), std::string::npos);
  const Result mixed = RunWillmore(
      "energy --input=" + folder_ + "/hexagon.off --free_loops=0", folder_);
  EXPECT_NE(mixed.out.find("\"boundary\":\"free\""), std::string::npos)
      << mixed.err;
}

TEST_F(CliTest, HelpDescribesCommandsAndFlags) {
  const Result top = RunWillmore("--help", folder_);
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("energy"), std::string::npos);
  const Result energy = RunWillmore("energy --help", folder_);
  EXPECT_EQ(energy.status, 0);
  EXPECT_NE(energy.out.find("--per_vertex"), std::string::npos);
  EXPECT_NE(energy.out.find("--boundary"), std::string::npos);
  // Each command's help lists its own flags and not another's.
  for (const auto& [command, own, foreign] :
       {std::tuple<const char*, const char*, const char*>{
            "energy", "--per_vertex", "--steps"},
        {"denoise", "--noise", "--integrator"},
        {"denoise", "--tangential_stiffness", "--solver"},
        {"flow", "--integrator", "--noise"},
        {"fill", "--border_area", "--free_sphere"},
        {"restore", "--along_normals", "--holes"}}) {
    const Result help = RunWillmore(std::string(command) + " --help", folder_);
    EXPECT_EQ(help.status, 0) << command;
    EXPECT_NE(help.out.find(std::string(own) + " ("), std::string::npos)
        << command << " " << own;
    EXPECT_EQ(help.out.find(std::string(foreign) + " ("), std::string::npos)
        << command << " " << foreign;
  }
}

struct BadCall {
  const char* name;
  std::string arguments;  // $D is replaced by the test folder
  const char* expected;
};

void PrintTo(const BadCall& bad, std::ostream* out) { *out << bad.name; }

class CliBadCallTest : public CliTest,
                       public ::testing::WithParamInterface<BadCall> {};

TEST_P(CliBadCallTest, FailsWithOneLineAndNoOutput) {
  std::string arguments = GetParam().arguments;
  for (size_t at; (at = arguments.find("$D")) != std::string::npos;) {
    arguments.replace(at, 2, folder_);
  }
  testing::WriteText(folder_ + "/bad.off",
                     "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  testing::WriteText(folder_ + "/sel.txt", "1\n99\n");
  testing::WriteText(folder_ + "/bad.flags",
                     "--input=" + folder_ + "/hexagon.off\n--frobnicate=2\n");
  const Result r = RunWillmore(arguments, folder_);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find(GetParam().expected), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(Exists(folder_ + "/out.ply"));
}

INSTANTIATE_TEST_SUITE_P(
    All, CliBadCallTest,
    ::testing::Values(
        BadCall{"MinimizeWithoutOutput", "minimize --input=$D/ico.obj",
                "--output is required"},
        BadCall{
            "MinimizeBadSolver",
            "minimize --input=$D/ico.obj --output=$D/out.ply --solver=magic",
            "--solver must be one of"},
        BadCall{"NegativeRelaxRounds",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--relax_rounds=-1",
                "--relax_rounds must be >= 0"},
        BadCall{"KinkRadiusOutOfRange",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--kink_radius=0.7",
                "--kink_radius must lie in [0, 0.5]"},
        BadCall{"UnknownSymmetry",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--symmetry=mirror",
                "--symmetry must be revolution or empty"},
        BadCall{"RevolutionOfAMeshNotOfRevolution",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--symmetry=revolution",
                "ico.obj: not a mesh of revolution"},
        BadCall{"RevolutionWithASolver",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--symmetry=revolution --solver=newton",
                "--symmetry=revolution takes no --solver"},
        BadCall{"KinkRadiusWithACeresTrustRegion",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--kink_radius=0.01 --solver=dogleg",
                "--kink_radius takes newton"},
        BadCall{
            "MinimizeBadResidual",
            "minimize --input=$D/ico.obj --output=$D/out.ply --residual=cube",
            "--residual"},
        BadCall{"GradientResidualWithALineSearch",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--solver=lbfgs --residual=gradient",
                "--residual=gradient takes --solver=lm or dogleg"},
        BadCall{"GradientResidualInABackwardEulerFlow",
                "flow --input=$D/ico.obj --output=$D/out.ply "
                "--integrator=backward-euler --residual=gradient",
                "--residual=gradient solves the static problem"},
        BadCall{"MinimizeNothingFree",
                "minimize --input=$D/hexagon.off --output=$D/out.ply "
                "--fixed_rings=1",
                "no vertex is free"},
        BadCall{"FlowNegativeRelaxation",
                "flow --input=$D/ico.obj --output=$D/out.ply "
                "--relax_iterations=-1",
                "--relax_iterations must be >= 0"},
        BadCall{"FlowZeroDt",
                "flow --input=$D/ico.obj --output=$D/out.ply --dt=0",
                "--dt must be > 0"},
        BadCall{"FlowNegativeDt",
                "flow --input=$D/ico.obj --output=$D/out.ply --dt=-1",
                "--dt must be > 0"},
        BadCall{"FlowZeroSteps",
                "flow --input=$D/ico.obj --output=$D/out.ply --steps=0",
                "must be > 0"},
        BadCall{"FlowBadIntegrator",
                "flow --input=$D/ico.obj --output=$D/out.ply --integrator=rk4",
                "--integrator"},
        BadCall{
            "FlowSnapshotsWithoutFolder",
            "flow --input=$D/ico.obj --output=$D/out.ply --snapshot_every=2",
            "--snapshot_dir"},
        BadCall{"RestoreOfAWholeClosedMesh",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,0,10",
                "ico.obj: the selection frees 12 vertices with no held "
                "vertex"},
        BadCall{"NewtonHandOverTakesABool",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--newton_hand_over=maybe",
                "newton_hand_over"},
        BadCall{"RestoreWithoutSelection",
                "restore --input=$D/ico.obj --output=$D/out.ply",
                "exactly one of --free_vertices"},
        BadCall{"RestoreTwoSelections",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,0,1 "
                "--free_property=mask",
                "exactly one of"},
        BadCall{"RestoreBadSphere",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,1",
                "--free_sphere must be x,y,z,r"},
        BadCall{"RestoreIndexOutOfRange",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_vertices=$D/sel.txt",
                "sel.txt: line 2: vertex 99 is out of range"},
        BadCall{"RestoreNothingFree",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=9,9,9,0.1",
                "no vertex is free"},
        BadCall{"RestoreMissingProperty",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_property=mask",
                "has no vertex property 'mask'"},
        BadCall{"DenoiseZeroSteps",
                "denoise --input=$D/ico.obj --output=$D/out.ply "
                "--scale=1 --time_steps=0",
                "--time_steps must be > 0"},
        BadCall{"DenoiseNegativeScale",
                "denoise --input=$D/ico.obj --output=$D/out.ply --scale=-1",
                "--scale must be a number >= 0"},
        BadCall{"DenoiseNegativeNoise",
                "denoise --input=$D/ico.obj --output=$D/out.ply --noise=-0.1",
                "--noise must be a number >= 0"},
        BadCall{"DenoiseZeroDiscrepancy",
                "denoise --input=$D/ico.obj --output=$D/out.ply "
                "--discrepancy=0",
                "--discrepancy must be > 0"},
        BadCall{"DenoiseTakesNoFlowSteps",
                "denoise --input=$D/ico.obj --output=$D/out.ply --steps=5",
                "--steps does not apply to 'willmore denoise'"},
        BadCall{"DenoiseZeroTangentialStiffness",
                "denoise --input=$D/ico.obj --output=$D/out.ply "
                "--tangential_stiffness=0",
                "--tangential_stiffness must be > 0"},
        BadCall{"DenoiseNegativeFlipTolerance",
                "denoise --input=$D/ico.obj --output=$D/out.ply "
                "--flip_tolerance=-0.1",
                "--flip_tolerance must be a number of radians >= 0"},
        BadCall{"DenoiseNegativeInputRelaxation",
                "denoise --input=$D/ico.obj --output=$D/out.ply "
                "--relax_input=-1",
                "--relax_input must be >= 0"},
        BadCall{"FillNegativeRelaxRounds",
                "fill --input=$D/hexagon.off --output=$D/out.ply "
                "--relax_rounds=-1",
                "--relax_rounds must be >= 0"},
        BadCall{"FillBorderAreaOutOfRange",
                "fill --input=$D/hexagon.off --output=$D/out.ply "
                "--border_area=2",
                "--border_area must be in [0, 1]"},
        BadCall{"FillZeroRefineDensity",
                "fill --input=$D/hexagon.off --output=$D/out.ply "
                "--refine_density=0",
                "--refine_density must be a number > 0"},
        BadCall{"FillNanRefineDensity",
                "fill --input=$D/hexagon.off --output=$D/out.ply "
                "--refine_density=nan",
                "--refine_density must be a number > 0"},
        BadCall{"FillNegativeDenserDensity",
                "fill --input=$D/hexagon.off --output=$D/out.ply "
                "--denser_density=-1",
                "--denser_density must be a number >= 0 (0: no test)"},
        BadCall{"FillDenserMarginOutOfRange",
                "fill --input=$D/hexagon.off --output=$D/out.ply "
                "--denser_margin=1.5",
                "--denser_margin must be in (0, 1]"},
        BadCall{"RestoreZeroRounds",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,1,0.5 --restore_rounds=0",
                "--restore_rounds must be > 0"},
        BadCall{"RestoreNegativeScale",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,1,0.5 --restore_scale=-1",
                "--restore_scale must be >= 0 (0: the fair alone; inf: the "
                "Willmore patch)"},
        BadCall{"RestoreNaNScale",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,1,0.5 --restore_scale=nan",
                "--restore_scale must be >= 0 (0: the fair alone; inf: the "
                "Willmore patch)"},
        BadCall{"RestoreZeroPatches",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,1,0.5 --restore_patches=0",
                "--restore_patches must be > 0"},
        BadCall{"RestoreNegativeRelax",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,1,0.5 --restore_relax=-1",
                "--restore_relax must be >= 0 (0: no relaxation)"},
        BadCall{"RestoreChoiceAndScale",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,1,0.5 --restore_choice --restore_scale=3",
                "--restore_choice chooses the start and the scale; give it or "
                "--restore_start and --restore_scale, not both"},
        BadCall{"RestoreUnknownStart",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,1,0.5 --restore_start=harmonic",
                "--restore_start must be cotan or uniform, not 'harmonic'"},
        BadCall{"RestoreSolverNeedsFreeMotion",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_sphere=0,0,1,0.5 --solver=lm",
                "--solver=lm applies to restore with --along_normals=false"},
        BadCall{"FillNegativeProgressWindow",
                "fill --input=$D/hexagon.off --output=$D/out.ply "
                "--progress_window=-1",
                "--progress_window must be >= 0"},
        BadCall{"RenderColourUnknown",
                "denoise --input=$D/ico.obj --output=$D/out.ply "
                "--render_colour=pink",
                "--render_colour must be energy or grey"},
        BadCall{"FreeLoopOutOfRange",
                "energy --input=$D/hexagon.off --free_loops=3",
                "--free_loops names loop 3, but"},
        BadCall{"FreeLoopsMalformed",
                "energy --input=$D/hexagon.off --free_loops=a,b",
                "--free_loops must list loop indices"},
        BadCall{"FlagOfAnotherCommand", "energy --input=$D/ico.obj --steps=3",
                "--steps does not apply to 'willmore energy'"},
        BadCall{"UnknownCommand", "frobnicate", "unknown command 'frobnicate'"},
        BadCall{"OnlyFlags", "--input=$D/ico.obj", "no command given"},
        BadCall{"MissingInput", "energy --per_vertex=$D/out.ply",
                "--input is required"},
        BadCall{"MissingFile",
                "energy --input=$D/none.obj --per_vertex=$D/out.ply",
                "none.obj: cannot open"},
        BadCall{"BadMesh", "energy --input=$D/bad.off --per_vertex=$D/out.ply",
                "bad.off: face 0 (line 6): vertex index 7 is out of range"},
        BadCall{"UnknownFlag", "energy --input=$D/ico.obj --frobnicate=1",
                "frobnicate"},
        BadCall{"BadBoundary", "energy --input=$D/ico.obj --boundary=loose",
                "--boundary must be 'fixed' or 'free'"},
        BadCall{"BadEpsilon", "energy --input=$D/ico.obj --singular_sin=2",
                "--singular_sin"},
        BadCall{"MalformedNumber",
                "energy --input=$D/ico.obj --singular_sin=abc", "singular_sin"},
        BadCall{"OutputFolderMissing",
                "energy --input=$D/ico.obj --per_vertex=$D/no/out.ply",
                "does not exist"},
        BadCall{"PerVertexNotPly",
                "energy --input=$D/ico.obj --per_vertex=$D/out.obj",
                "must name a .ply file"},
        BadCall{"StrayArgument", "energy --input=$D/ico.obj extra",
                "unexpected argument 'extra'"},
        BadCall{"FillClosedMesh", "fill --input=$D/ico.obj --output=$D/out.ply",
                "ico.obj: no hole to fill (0 boundary loops"},
        BadCall{"FillHoleOutOfRange",
                "fill --input=$D/hexagon.off --output=$D/out.ply --holes=1",
                "has 1 boundary loops (0-based), not 1"},
        BadCall{"FillMalformedHoles",
                "fill --input=$D/hexagon.off --output=$D/out.ply --holes=x",
                "--holes must be 'all' or loop numbers"},
        BadCall{"FillTooSmallLimit",
                "fill --input=$D/hexagon.off --output=$D/out.ply "
                "--max_hole_edges=5",
                "no hole to fill"},
        BadCall{"FillNegativeLimit",
                "fill --input=$D/hexagon.off --output=$D/out.ply "
                "--max_hole_edges=-1",
                "--max_hole_edges must be >= 0"},
        BadCall{"FillTakesNoFreeLoops",
                "fill --input=$D/hexagon.off --output=$D/out.ply "
                "--free_loops=0",
                "--free_loops does not apply to 'willmore fill'"},
        BadCall{"DoglegWithCgnr",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--solver=dogleg --linear_solver=cgnr",
                "--solver=dogleg needs --linear_solver=cholesky"},
        BadCall{"CompareWithoutOutDir", "compare --input=$D/ico.obj",
                "--out_dir is required"},
        BadCall{"CompareUnknownSolver",
                "compare --input=$D/ico.obj --out_dir=$D/c --solvers=magic",
                "--solvers: unknown solver 'magic'"},
        BadCall{"CompareBadResidual",
                "compare --input=$D/ico.obj --out_dir=$D/c --residuals=cube",
                "--residuals: 'chord', 'scalar' or 'gradient', not 'cube'"},
        BadCall{"RenderBeforeWithoutRender",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--render_before",
                "--render_before needs --render"},
        BadCall{"ConfigWithUnknownFlag",
                "fill --flagfile=$D/bad.flags --output=$D/out.ply",
                "frobnicate"},
        // Area and volume constraints (surface_constraints.h).
        BadCall{"VolumeOnAnOpenMesh",
                "minimize --input=$D/hexagon.off --output=$D/out.ply "
                "--fixed_rings=0 --keep_volume",
                "needs a closed mesh"},
        BadCall{"NegativeArea",
                "minimize --input=$D/ico.obj --output=$D/out.ply --area=-1",
                "--area must be > 0"},
        BadCall{"ZeroVolume",
                "flow --input=$D/ico.obj --output=$D/out.ply --volume=0",
                "--volume must be > 0"},
        BadCall{"ReducedVolumeAboveOne",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--reduced_volume=1.5",
                "--reduced_volume must lie in (0, 1]"},
        BadCall{"ReducedVolumeZero",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--reduced_volume=0",
                "--reduced_volume must lie in (0, 1]"},
        BadCall{"ConstraintsWithAFreeBoundary",
                "minimize --input=$D/hexagon.off --output=$D/out.ply "
                "--boundary=free --keep_area",
                "do not go with --boundary=free"},
        BadCall{"TwoWaysOfSettingTheVolume",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--keep_volume --reduced_volume=0.7",
                "give at most one"},
        BadCall{"AreaAndVolumeNoSurfaceHas",
                "minimize --input=$D/ico.obj --output=$D/out.ply --area=1 "
                "--volume=10",
                "exceeds the round sphere's 1"},
        BadCall{"ConstraintsWithATrustRegion",
                "minimize --input=$D/ico.obj --output=$D/out.ply "
                "--keep_volume --solver=lm",
                "does not hold area or volume constraints"},
        BadCall{"ConstraintsOnRestore",
                "restore --input=$D/ico.obj --output=$D/out.ply "
                "--free_vertices=$D/sel.txt --keep_area",
                "--keep_area does not apply to 'willmore restore"}),
    [](const ::testing::TestParamInfo<BadCall>& info) {
      return info.param.name;
    });

// Every broken mesh the loader refuses, through the real executable: exit
// status 1, one line naming the file and the problem, no output file.
class CliBadMeshTest : public CliTest,
                       public ::testing::WithParamInterface<testing::BadInput> {
};

TEST_P(CliBadMeshTest, IsRefusedWithoutOutput) {
  const testing::BadInput& bad = GetParam();
  const std::string path = folder_ + "/" + bad.file;
  testing::WriteText(path, bad.contents);
  for (const std::string& command :
       {"energy --input=" + path + " --per_vertex=" + folder_ + "/out.ply",
        "minimize --input=" + path + " --output=" + folder_ + "/out.ply"}) {
    const Result r = RunWillmore(command, folder_);
    EXPECT_EQ(r.status, 1) << command;
    EXPECT_EQ(r.err.rfind("willmore: error: " + path + ": ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(bad.expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(Exists(folder_ + "/out.ply")) << command;
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, CliBadMeshTest, ::testing::ValuesIn(testing::BadMeshes()),
    [](const ::testing::TestParamInfo<testing::BadInput>& info) {
      return std::string(info.param.name);
    });

TEST_F(CliTest, ResumedFlowMatchesAnUninterruptedOne) {
  TriangleMesh noisy = Icosphere(2);
  PerturbVertices(0.02, 3, &noisy);
  WriteMesh(folder_ + "/n.obj", noisy);
  const std::string common =
      "flow --input=" + folder_ + "/n.obj --dt=1e-3 --adaptive_dt ";
  ASSERT_EQ(
      RunWillmore(common + "--steps=8 --output=" + folder_ + "/straight.obj",
                  folder_)
          .status,
      0);
  ASSERT_EQ(RunWillmore(common + "--steps=3 --output=" + folder_ +
                            "/part.obj --checkpoint=" + folder_ +
                            "/c.bin --checkpoint_every=3",
                        folder_)
                .status,
            0);
  const Result resumed =
      RunWillmore(common + "--steps=8 --output=" + folder_ +
                      "/resumed.obj --resume=" + folder_ + "/c.bin",
                  folder_);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  auto bytes = [](const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
  };
  EXPECT_EQ(bytes(folder_ + "/resumed.obj"), bytes(folder_ + "/straight.obj"));
  // A checkpoint of another mesh, or no checkpoint at all, is refused.
  const Result other =
      RunWillmore("flow --input=" + folder_ + "/ico.obj --output=" + folder_ +
                      "/x.obj --resume=" + folder_ + "/c.bin",
                  folder_);
  EXPECT_NE(other.status, 0);
  EXPECT_NE(other.err.find("belongs to another mesh"), std::string::npos)
      << other.err;
  const Result garbage =
      RunWillmore("flow --input=" + folder_ + "/ico.obj --output=" + folder_ +
                      "/x.obj --resume=" + folder_ + "/ico.obj",
                  folder_);
  EXPECT_NE(garbage.err.find("not a willmore flow checkpoint"),
            std::string::npos)
      << garbage.err;
  EXPECT_FALSE(Exists(folder_ + "/x.obj"));
}

// Same input, options and thread count: the same bytes out.
TEST_F(CliTest, RepeatedRunsAreBitIdentical) {
  TriangleMesh noisy = Icosphere(3);
  PerturbVertices(0.02, 6, &noisy);
  WriteMesh(folder_ + "/n.obj", noisy);
  std::string outputs[2];
  for (int run = 0; run < 2; ++run) {
    const std::string out = folder_ + "/run" + std::to_string(run) + ".obj";
    const Result r =
        RunWillmore("minimize --input=" + folder_ + "/n.obj --output=" + out +
                        " --solver=lbfgs --max_iterations=30 --num_threads=2",
                    folder_);
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream file(out, std::ios::binary);
    std::stringstream bytes;
    bytes << file.rdbuf();
    outputs[run] = bytes.str();
  }
  EXPECT_FALSE(outputs[0].empty());
  EXPECT_EQ(outputs[0], outputs[1]);
}

TEST_F(CliTest, OutputEqualToInputNeedsOverwrite) {
  WriteMesh(folder_ + "/in.ply", Icosahedron());
  const Result refused =
      RunWillmore("energy --input=" + folder_ +
                      "/in.ply --per_vertex=" + folder_ + "/in.ply",
                  folder_);
  EXPECT_NE(refused.status, 0);
  EXPECT_NE(refused.err.find("--overwrite"), std::string::npos);
  const Result allowed =
      RunWillmore("energy --input=" + folder_ +
                      "/in.ply --per_vertex=" + folder_ + "/in.ply --overwrite",
                  folder_);
  EXPECT_EQ(allowed.status, 0) << allowed.err;
}

// lm on its defaults hands over to newton and says so in the report;
// --nonewton_hand_over keeps the trust region alone, which is still far
// from the sphere in the same iterations.
TEST_F(CliTest, MinimizeReportsTheHandOverToNewton) {
  WriteMesh(folder_ + "/ico3.obj", SubdividedIcosahedron(3));
  const std::string common = "minimize --input=" + folder_ +
                             "/ico3.obj --solver=lm --max_iterations=40 ";
  const Result r = RunWillmore(
      common + "--output=" + folder_ + "/a.obj --report=" + folder_ + "/a.json",
      folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_LT(JsonNumber(r.out, "W"), 1e-7);
  std::ifstream report(folder_ + "/a.json");
  std::stringstream text;
  text << report.rdbuf();
  EXPECT_NE(text.str().find("\"stages\""), std::string::npos);
  EXPECT_NE(text.str().find("\"solver\": \"lm (chord)\""), std::string::npos)
      << text.str().substr(0, 2000);
  EXPECT_NE(text.str().find("\"solver\": \"newton\""), std::string::npos);
  const Result alone = RunWillmore(
      "minimize --input=" + folder_ +
          "/ico3.obj --solver=lm --max_iterations=8 --nonewton_hand_over "
          "--output=" +
          folder_ + "/b.obj --report=" + folder_ + "/b.json",
      folder_);
  ASSERT_EQ(alone.status, 0) << alone.err;
  EXPECT_GT(JsonNumber(alone.out, "W"), 1.0);
  std::ifstream alone_report(folder_ + "/b.json");
  std::stringstream alone_text;
  alone_text << alone_report.rdbuf();
  EXPECT_EQ(alone_text.str().find("\"stages\""), std::string::npos);
  // compare names the stages of each run as well.
  const Result compared =
      RunWillmore("compare --input=" + folder_ +
                      "/ico3.obj --solvers=lm --out_dir=" + folder_ +
                      " --max_iterations=40",
                  folder_);
  ASSERT_EQ(compared.status, 0) << compared.err;
  EXPECT_NE(testing::ReadText(folder_ + "/compare.json")
                .find("\"solver\": \"newton\""),
            std::string::npos);
}

TEST_F(CliTest, MinimizeWritesMeshReportAndTrace) {
  TriangleMesh noisy = Icosphere(2);
  PerturbVertices(0.03, 1, &noisy);
  WriteMesh(folder_ + "/noisy.obj", noisy);
  const Result r = RunWillmore(
      "minimize --input=" + folder_ + "/noisy.obj --output=" + folder_ +
          "/round.ply --report=" + folder_ + "/r.json --trace=" + folder_ +
          "/t.csv --max_iterations=40 --v=1",
      folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  const TriangleMesh round = ReadMesh(folder_ + "/round.ply");
  EXPECT_EQ(round.num_vertices(), noisy.num_vertices());
  std::ifstream report(folder_ + "/r.json");
  std::stringstream text;
  text << report.rdbuf();
  for (const char* key :
       {"\"options\"", "\"input_energy\"", "\"result_energy\"", "\"trace\"",
        "\"termination\"", "\"timings\"", "\"linear_solve\""}) {
    EXPECT_NE(text.str().find(key), std::string::npos) << key;
  }
  std::ifstream trace(folder_ + "/t.csv");
  std::string header;
  std::getline(trace, header);
  EXPECT_EQ(header, "iteration,W,gradient_norm,step,accepted,wall_time");
  // The values: the trace starts at the input's W and ends at the printed
  // result's, which is the written mesh's (PLY holds doubles), and it has
  // one row per iteration.
  std::vector<double> Ws;
  for (std::string line; std::getline(trace, line);) {
    const size_t comma = line.find(',');
    Ws.push_back(std::strtod(line.c_str() + comma + 1, nullptr));
  }
  ASSERT_GE(Ws.size(), 2u);
  const WillmoreEnergy energy(BuildTopology(noisy), EnergyOptions());
  EXPECT_NEAR(Ws.front(), energy.Evaluate(noisy.positions), 1e-9 * Ws.front());
  const double printed = JsonNumber(r.out, "W");
  EXPECT_LT(printed, 0.1 * Ws.front());
  EXPECT_NEAR(*std::min_element(Ws.begin(), Ws.end()), printed,
              1e-9 * Ws.front());
  EXPECT_NEAR(energy.Evaluate(round.positions), printed, 1e-12 * Ws.front());
  EXPECT_EQ(static_cast<double>(Ws.size()) - 1,
            JsonNumber(r.out, "iterations"));
  // Progress went to stderr, one line per iteration with -v=1; without it,
  // a line a second: this run of well under a second logs its start only.
  EXPECT_NE(r.err.find("iteration 1: W"), std::string::npos);
  const Result quiet = RunWillmore("minimize --input=" + folder_ +
                                       "/noisy.obj --output=" + folder_ +
                                       "/quiet.ply --max_iterations=40",
                                   folder_);
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_NE(quiet.err.find("iteration 0: W"), std::string::npos);
  EXPECT_EQ(quiet.err.find("iteration 1: W"), std::string::npos) << quiet.err;
}

// Dogleg on the gradient equations from the command line: the icosahedron
// subdivided twice (the paper's start, flat faces) becomes round.
TEST_F(CliTest, MinimizeWithTheGradientResidual) {
  const TriangleMesh start = SubdividedIcosahedron(2);
  WriteMesh(folder_ + "/start.obj", start);
  const Result r = RunWillmore(
      "minimize --input=" + folder_ + "/start.obj --output=" + folder_ +
          "/round.ply --solver=dogleg --residual=gradient --max_iterations=60",
      folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  const TriangleMesh round = ReadMesh(folder_ + "/round.ply");
  const WillmoreEnergy energy(BuildTopology(round), EnergyOptions());
  EXPECT_LT(energy.Evaluate(round.positions),
            1e-6 * energy.Evaluate(start.positions));
}

// Newton from the command line: the icosahedron split twice becomes the
// round sphere to W's roundoff, and the report's message counts its
// conjugate-gradient iterations.
TEST_F(CliTest, MinimizeWithNewton) {
  const TriangleMesh start = SubdividedIcosahedron(2);
  WriteMesh(folder_ + "/start.obj", start);
  const Result r = RunWillmore(
      "minimize --input=" + folder_ + "/start.obj --output=" + folder_ +
          "/round.ply --solver=newton --report=" + folder_ + "/r.json",
      folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"termination\":\"CONVERGENCE\""), std::string::npos)
      << r.out;
  const TriangleMesh round = ReadMesh(folder_ + "/round.ply");
  const WillmoreEnergy energy(BuildTopology(round), EnergyOptions());
  EXPECT_LT(energy.Evaluate(round.positions), 1e-12);
  EXPECT_NE(testing::ReadText(folder_ + "/r.json")
                .find("conjugate-gradient iterations"),
            std::string::npos);
}

TEST_F(CliTest, InterruptedFlowKeepsItsBestStateAndExits130) {
  TriangleMesh noisy = Icosphere(4);
  PerturbVertices(0.01, 1, &noisy);
  WriteMesh(folder_ + "/big.obj", noisy);
  // SIGINT only once the flow logs its first iterations: before its handler
  // is installed, a background job of a non-interactive shell ignores it.
  const std::string log = folder_ + "/flow.log";
  const std::string command =
      std::string(WILLMORE_EXECUTABLE) + " flow --input=" + folder_ +
      "/big.obj --output=" + folder_ + "/out.obj --report=" + folder_ +
      "/r.json --integrator=forward-euler --dt=1e-7 --steps=100000000 --v=1 " +
      "2>" + log + " >/dev/null & pid=$!; " +
      "for i in $(seq 600); do grep -q \"iteration 2:\" " + log +
      " && break; sleep 0.1; done; kill -INT $pid; wait $pid";
  const int status = std::system(("bash -c '" + command + "'").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 130) << testing::ReadText(log);
  const std::string report = testing::ReadText(folder_ + "/r.json");
  EXPECT_NE(report.find("\"termination\": \"INTERRUPTED\""), std::string::npos);
  // The written mesh is the flow's state: its W is the report's result W,
  // below the input's (the flow had taken steps).
  const TriangleMesh out = ReadMesh(folder_ + "/out.obj");
  ASSERT_EQ(out.num_vertices(), noisy.num_vertices());
  const WillmoreEnergy energy(BuildTopology(noisy), EnergyOptions());
  const size_t result = report.find("\"result_energy\"");
  ASSERT_NE(result, std::string::npos);
  const size_t w_at = report.find("\"W\": ", result);
  ASSERT_NE(w_at, std::string::npos);
  const double reported_W = std::strtod(report.c_str() + w_at + 5, nullptr);
  EXPECT_NEAR(energy.Evaluate(out.positions), reported_W, 1e-9 * reported_W);
  EXPECT_LT(reported_W, energy.Evaluate(noisy.positions));
}

// A Moebius strip and a Klein bottle: W, minimize and flow take them, the
// output keeps each face as it came, and what needs an orientation refuses
// them in one line with no output.
TEST_F(CliTest, NonOrientableMeshes) {
  const TriangleMesh strip = MoebiusStrip(24, 4, 0.3);
  const TriangleMesh klein = KleinBottle(3, 24, 12);
  WriteMesh(folder_ + "/strip.off", strip);
  WriteMesh(folder_ + "/klein.off", klein);
  const Result energy =
      RunWillmore("energy --input=" + folder_ + "/klein.off", folder_);
  ASSERT_EQ(energy.status, 0) << energy.err;
  const WillmoreEnergy klein_energy(BuildTopology(klein), EnergyOptions());
  EXPECT_NEAR(JsonNumber(energy.out, "W"),
              klein_energy.Evaluate(klein.positions), 1e-9);
  for (const std::string command :
       {"minimize --max_iterations=200", "flow --steps=3 --dt=1e-4"}) {
    const Result r =
        RunWillmore(command + " --input=" + folder_ +
                        "/strip.off --output=" + folder_ + "/moved.off",
                    folder_);
    ASSERT_EQ(r.status, 0) << command << ": " << r.err;
    const TriangleMesh moved = ReadMesh(folder_ + "/moved.off");
    EXPECT_EQ(moved.triangles, strip.triangles) << command;
    EXPECT_LT(JsonNumber(r.out, "W"),
              WillmoreEnergy(BuildTopology(strip), EnergyOptions())
                  .Evaluate(strip.positions))
        << command;
  }
  for (const auto& [command, expected] :
       std::vector<std::pair<std::string, std::string>>{
           {"fill --input=$D/strip.off", "fill (its patches"},
           {"denoise --input=$D/klein.off", "denoise (it moves"},
           {"restore --input=$D/strip.off --free_sphere=1,0,0,0.5",
            "restore --along_normals"},
           {"minimize --input=$D/klein.off --keep_volume",
            "consistently oriented faces"}}) {
    std::string arguments = command + " --output=$D/out.ply";
    for (size_t at; (at = arguments.find("$D")) != std::string::npos;)
      arguments.replace(at, 2, folder_);
    const Result r = RunWillmore(arguments, folder_);
    EXPECT_EQ(r.status, 1) << command;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cannot be oriented"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(Exists(folder_ + "/out.ply")) << command;
  }
}

TEST_F(CliTest, RestoreAndDenoiseRun) {
  TriangleMesh sphere = Icosphere(3);
  PerturbVertices(0.01, 4, &sphere);
  WriteMesh(folder_ + "/s.obj", sphere);
  testing::WriteText(folder_ + "/patch.txt", "0\n1\n2\n3\n");
  const Result restore =
      RunWillmore("restore --input=" + folder_ + "/s.obj --output=" + folder_ +
                      "/r.obj --free_vertices=" + folder_ +
                      "/patch.txt --max_iterations=20",
                  folder_);
  EXPECT_EQ(restore.status, 0) << restore.err;
  const TriangleMesh restored = ReadMesh(folder_ + "/r.obj");
  int moved = 0;
  for (int v = 0; v < sphere.num_vertices(); ++v)
    moved += restored.positions.col(v) != sphere.positions.col(v);
  EXPECT_GT(moved, 0);
  EXPECT_LE(moved, 4);
  const Result denoise =
      RunWillmore("denoise --input=" + folder_ + "/s.obj --output=" + folder_ +
                      "/d.obj --report=" + folder_ + "/d.json",
                  folder_);
  EXPECT_EQ(denoise.status, 0) << denoise.err;
  EXPECT_NE(denoise.err.find("enclosed volume"), std::string::npos);
  // The result read back: as many vertices, the input's volume (a closed
  // mesh with nothing held is rescaled to it), and some vertex moved.
  const TriangleMesh denoised = ReadMesh(folder_ + "/d.obj");
  ASSERT_EQ(denoised.num_vertices(), sphere.num_vertices());
  EXPECT_NEAR(EnclosedVolume(denoised.positions, denoised.triangles) /
                  EnclosedVolume(sphere.positions, sphere.triangles),
              1, 1e-9);
  EXPECT_GT((denoised.positions - sphere.positions).norm(), 0);
  EXPECT_NE(
      testing::ReadText(folder_ + "/d.json").find("\"volume_rescaled\": true"),
      std::string::npos);
  // Inside a selection only: the vertices outside the ball stay, some inside
  // move, and with vertices held the volume is not rescaled.
  const Eigen::Vector3d centre = sphere.positions.col(0);
  const Result local =
      RunWillmore("denoise --input=" + folder_ + "/s.obj --output=" + folder_ +
                      "/l.obj --report=" + folder_ +
                      "/l.json --free_sphere=" + std::to_string(centre.x()) +
                      "," + std::to_string(centre.y()) + "," +
                      std::to_string(centre.z()) + ",0.6",
                  folder_);
  ASSERT_EQ(local.status, 0) << local.err;
  const TriangleMesh patch = ReadMesh(folder_ + "/l.obj");
  int inside_moved = 0;
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const bool inside = (sphere.positions.col(v) - centre).norm() <= 0.6;
    const bool moved_v = patch.positions.col(v) != sphere.positions.col(v);
    if (!inside) {
      EXPECT_FALSE(moved_v) << v;
    }
    inside_moved += inside && moved_v;
  }
  EXPECT_GT(inside_moved, 0);
  EXPECT_NE(
      testing::ReadText(folder_ + "/l.json").find("\"volume_rescaled\": false"),
      std::string::npos);
}

// W sees circles, not lengths: fairing the elephant's 106 holes lowers W by
// shrinking an edge of one patch to nothing (from 3.9e-3 to 5.5e-7 in 200
// iterations).  By default the run stops before an edge with a free end (a
// new vertex) falls below 0.01 of the shortest such edge at the start (the
// bi-Laplace patches, which --nofair writes), and keeps the iterate before;
// with --min_edge_ratio=0 it goes on, and says on stderr that an edge
// collapsed.
TEST_F(CliTest, FillStopsBeforeAnEdgeCollapses) {
  const std::string input =
      std::string(WILLMORE_DATA_DIR) + "/elephant-with-holes.off";
  const int num_input_vertices = ReadMesh(input).num_vertices();
  // Run to the iteration limit: this is about the guard, not about the
  // progress rule that usually ends a fill first.  Without the welds at the
  // loops' pinches, whose folded patches are where an edge collapses (with
  // them the fill runs its 200 iterations with no edge shrinking).
  const std::string common = "fill --input=" + input +
                             " --num_threads=1 --progress_window=0 "
                             "--noweld_pinches --nofair_fallback "
                             "--relax_rounds=0 --nofill_choice ";
  // The shortest edge with an end at a new vertex, independently of the
  // tracker.
  auto shortest_free_edge = [num_input_vertices](const TriangleMesh& mesh) {
    double shortest = 1e300;
    for (int t = 0; t < mesh.num_triangles(); ++t) {
      for (int s = 0; s < 3; ++s) {
        const int a = mesh.triangles(s, t), b = mesh.triangles((s + 1) % 3, t);
        if (a >= num_input_vertices || b >= num_input_vertices)
          shortest = std::min(
              shortest, (mesh.positions.col(a) - mesh.positions.col(b)).norm());
      }
    }
    return shortest;
  };
  ASSERT_EQ(RunWillmore(common + "--nofair --output=" + folder_ + "/start.obj",
                        folder_)
                .status,
            0);
  const TriangleMesh start = ReadMesh(folder_ + "/start.obj");
  ASSERT_GT(start.num_vertices(), num_input_vertices);
  const double start_edge = shortest_free_edge(start);

  const Result guarded =
      RunWillmore(common + "--output=" + folder_ +
                      "/guarded.obj --report=" + folder_ + "/guarded.json",
                  folder_);
  ASSERT_EQ(guarded.status, 0) << guarded.err;
  EXPECT_NE(guarded.out.find("\"termination\":\"EDGE_COLLAPSE\""),
            std::string::npos)
      << guarded.out;
  EXPECT_EQ(guarded.err.find("an edge shrank"), std::string::npos)
      << guarded.err;
  const TriangleMesh kept = ReadMesh(folder_ + "/guarded.obj");
  EXPECT_GE(shortest_free_edge(kept), 0.01 * start_edge);
  EXPECT_NE(
      testing::ReadText(folder_ + "/guarded.json").find("\"shortest_edge\""),
      std::string::npos);

  const Result unguarded = RunWillmore(
      common + "--min_edge_ratio=0 --output=" + folder_ + "/unguarded.obj",
      folder_);
  ASSERT_EQ(unguarded.status, 0) << unguarded.err;
  EXPECT_NE(unguarded.err.find("unguarded.obj: an edge shrank to"),
            std::string::npos)
      << unguarded.err;
  const TriangleMesh collapsed = ReadMesh(folder_ + "/unguarded.obj");
  const EdgeLengthSummary edges =
      SummarizeEdgeLengths(collapsed.positions, collapsed.triangles);
  EXPECT_LT(edges.shortest, 1e-3 * edges.median);
  EXPECT_LT(shortest_free_edge(collapsed), 0.01 * start_edge);
  // The guard gave up a little W to keep the mesh.
  const WillmoreEnergy energy(BuildTopology(start), EnergyOptions());
  EXPECT_GT(energy.Evaluate(kept.positions),
            energy.Evaluate(collapsed.positions));
  EXPECT_LT(energy.Evaluate(kept.positions), energy.Evaluate(start.positions));

  // By default a fairing stopped at the guard goes on in rounds of
  // relaxation, each ending where a triangle at a new vertex would fall
  // below half the start's smallest angle: it ends CONVERGENCE with every
  // such triangle above that floor.
  const std::string fallback_common = "fill --input=" + input +
                                      " --num_threads=1 --progress_window=0 "
                                      "--noweld_pinches --nofill_choice ";
  const Result rounds = RunWillmore(
      fallback_common + "--output=" + folder_ + "/rounds.obj", folder_);
  ASSERT_EQ(rounds.status, 0) << rounds.err;
  EXPECT_NE(rounds.out.find("\"termination\":\"CONVERGENCE\""),
            std::string::npos)
      << rounds.out;
  std::vector<char> old_vertex;
  auto smallest_new_angle = [&](const TriangleMesh& mesh) {
    old_vertex.assign(mesh.num_vertices(), 0);
    for (int v = 0; v < num_input_vertices; ++v) old_vertex[v] = 1;
    return SmallestTriangleAngle(mesh.positions, mesh.triangles, old_vertex);
  };
  EXPECT_GE(smallest_new_angle(ReadMesh(folder_ + "/rounds.obj")),
            0.5 * smallest_new_angle(start));
  EXPECT_GE(shortest_free_edge(ReadMesh(folder_ + "/rounds.obj")),
            0.01 * start_edge);

  // Without the rounds, a fairing stopped at the guard is redone along the
  // normals from the bi-Laplace start: it ends on its tolerance, with no
  // edge shorter than the start's shortest.
  const Result fallback =
      RunWillmore(fallback_common + "--relax_rounds=0 --output=" + folder_ +
                      "/fallback.obj --report=" + folder_ + "/fallback.json",
                  folder_);
  ASSERT_EQ(fallback.status, 0) << fallback.err;
  EXPECT_NE(fallback.out.find("\"termination\":\"CONVERGENCE\""),
            std::string::npos)
      << fallback.out;
  EXPECT_NE(fallback.err.find("faired along the normals instead"),
            std::string::npos)
      << fallback.err;
  EXPECT_NE(testing::ReadText(folder_ + "/fallback.json")
                .find("\"fell_back_along_normals\": true"),
            std::string::npos);
  EXPECT_GE(shortest_free_edge(ReadMesh(folder_ + "/fallback.obj")),
            0.5 * start_edge);

  const Result bad = RunWillmore(
      common + "--min_edge_ratio=1 --output=" + folder_ + "/bad.obj", folder_);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("--min_edge_ratio must be in [0, 1)"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(Exists(folder_ + "/bad.obj"));
}

TEST_F(CliTest, FillClosesTheChosenHolesOnly) {
  // A spherical patch with a six-sided hole (30 edges) and an outer border
  // (72 edges): --max_hole_edges=30 fills the hole and leaves the border.
  WriteMesh(folder_ + "/hex.obj", SphericalHexagon(12, 5, 1.2));
  const Result r = RunWillmore(
      "fill --input=" + folder_ + "/hex.obj --output=" + folder_ +
          "/filled.ply --max_hole_edges=30 --report=" + folder_ + "/r.json",
      folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"boundary_loops\":1,"), std::string::npos) << r.out;
  // One line for all the holes on stderr; each hole in the report.
  EXPECT_NE(r.err.find("filled 1 hole with "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("hole 1: 30 edges"), std::string::npos) << r.err;
  const TriangleMesh filled = ReadMesh(folder_ + "/filled.ply");
  const TriangleMesh input = ReadMesh(folder_ + "/hex.obj");
  EXPECT_GT(filled.num_vertices(), input.num_vertices());
  // The input's vertices stay where they were (they are all held).
  for (int v = 0; v < input.num_vertices(); ++v)
    EXPECT_EQ(filled.positions.col(v), input.positions.col(v)) << v;
  std::ifstream report(folder_ + "/r.json");
  std::stringstream text;
  text << report.rdbuf();
  EXPECT_NE(text.str().find("\"loop\": 1,"), std::string::npos);
  EXPECT_NE(text.str().find("\"boundary_edges\": 30,"), std::string::npos);
  for (const char* key :
       {"\"holes\": [", "\"largest_dihedral_jump\": ", "\"input_energy\"",
        "\"result_energy\"", "\"trace\"", "\"triangulation_time\""}) {
    EXPECT_NE(text.str().find(key), std::string::npos) << key;
  }
  // The changed region is the patch: its triangles and their smallest
  // angle, against the added triangles of the output, found independently.
  const std::vector<int> added = AddedTriangles(filled, input);
  const size_t region = text.str().find("\"changed_region\": {");
  ASSERT_NE(region, std::string::npos);
  const std::string changed = text.str().substr(region, 200);
  EXPECT_EQ(JsonNumber(changed, "triangles"), added.size());
  const size_t holes = text.str().find("\"holes\": [");
  ASSERT_NE(holes, std::string::npos);
  EXPECT_EQ(JsonNumber(changed, "triangles"),
            JsonNumber(text.str().substr(holes), "triangles"));  // the hole's
  Eigen::Matrix3Xi patch(3, added.size());
  for (size_t k = 0; k < added.size(); ++k)
    patch.col(k) = filled.triangles.col(added[k]);
  EXPECT_NEAR(JsonNumber(changed, "smallest_angle"),
              SmallestTriangleAngle(filled.positions, patch) * 180 / M_PI,
              1e-9);
  EXPECT_NE(changed.find("\"input_smallest_angle\": null"), std::string::npos)
      << changed;
}

// elephant-with-holes.off's holes were cut through vertices: 65 points sit
// twice on their loops.  The fill welds each pair, so that the output has one
// vertex there as the uncut elephant does, and reports the welds per hole;
// every other input vertex stays where it was, in its order.
TEST_F(CliTest, FillWeldsThePointsAHoleLoopPassesTwice) {
  const std::string input =
      std::string(WILLMORE_DATA_DIR) + "/elephant-with-holes.off";
  const TriangleMesh holed = ReadMesh(input);
  const Result r =
      RunWillmore("fill --input=" + input + " --output=" + folder_ +
                      "/filled.off --report=" + folder_ + "/r.json",
                  folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string report = testing::ReadText(folder_ + "/r.json");
  int welded = 0, new_vertices = 0;
  for (size_t at = report.find("\"welded_vertices\": ");
       at != std::string::npos;
       at = report.find("\"welded_vertices\": ", at + 1)) {
    welded += std::stoi(report.substr(at + 19));
  }
  for (size_t at = report.find("\"new_vertices\": "); at != std::string::npos;
       at = report.find("\"new_vertices\": ", at + 1)) {
    new_vertices += std::stoi(report.substr(at + 16));
  }
  // Counted independently: input vertices at a position met before.
  std::set<std::array<double, 3>> seen;
  int repeated = 0;
  for (int v = 0; v < holed.num_vertices(); ++v) {
    const Eigen::Vector3d p = holed.positions.col(v);
    repeated += !seen.insert({p.x(), p.y(), p.z()}).second;
  }
  EXPECT_EQ(repeated, 65);
  EXPECT_EQ(welded, repeated);
  const TriangleMesh filled = ReadMesh(folder_ + "/filled.off");
  EXPECT_EQ(filled.num_vertices(),
            holed.num_vertices() - welded + new_vertices);
  // No two vertices of the output share a position.
  seen.clear();
  for (int v = 0; v < filled.num_vertices(); ++v) {
    const Eigen::Vector3d p = filled.positions.col(v);
    EXPECT_TRUE(seen.insert({p.x(), p.y(), p.z()}).second) << v;
  }
  // Without the welds the input's vertices are all kept.
  const Result kept = RunWillmore("fill --noweld_pinches --input=" + input +
                                      " --output=" + folder_ + "/kept.off",
                                  folder_);
  ASSERT_EQ(kept.status, 0) << kept.err;
  EXPECT_GT(ReadMesh(folder_ + "/kept.off").num_vertices(),
            holed.num_vertices());
}

// An open grid (a scan's outer border) with two inner holes: by default the
// holes are filled and the border stays open, said on stderr and in the
// report; naming the border's loop in --holes fills it too.
TEST_F(CliTest, FillLeavesTheOuterBorderOfAnOpenGridOpen) {
  const int n = 20;
  TriangleMesh grid;
  grid.positions.resize(3, n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // A gentle bump, so that the fill has something to follow.
      const double x = i - 9.5, y = j - 9.5;
      grid.positions.col(i * n + j) =
          Eigen::Vector3d(x, y, 3 * std::exp(-(x * x + y * y) / 60));
    }
  }
  std::vector<Eigen::Vector3i> faces;
  auto in_hole = [](int i, int j) {
    return (i >= 4 && i < 7 && j >= 4 && j < 7) ||
           (i >= 12 && i < 15 && j >= 11 && j < 14);
  };
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      if (in_hole(i, j)) continue;
      const int a = i * n + j, b = a + n, c = a + n + 1, d = a + 1;
      faces.emplace_back(a, b, c);
      faces.emplace_back(a, c, d);
    }
  }
  grid.triangles.resize(3, faces.size());
  for (size_t f = 0; f < faces.size(); ++f) grid.triangles.col(f) = faces[f];
  WriteMesh(folder_ + "/grid.obj", grid);
  const MeshTopology input_topology =
      BuildTopology(ReadMesh(folder_ + "/grid.obj"));
  ASSERT_EQ(input_topology.num_boundary_loops(), 3);
  int border = 0;
  for (int l = 0; l < 3; ++l) {
    if (input_topology.boundary_loops[l].size() == 4 * (n - 1)) border = l;
  }
  const Result r =
      RunWillmore("fill --input=" + folder_ + "/grid.obj --output=" + folder_ +
                      "/filled.obj --report=" + folder_ + "/r.json",
                  folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(
      r.err.find("loop " + std::to_string(border) + " (76 edges, spanning"),
      std::string::npos)
      << r.err;
  const MeshTopology filled = BuildTopology(ReadMesh(folder_ + "/filled.obj"));
  ASSERT_EQ(filled.num_boundary_loops(), 1);
  EXPECT_EQ(filled.boundary_loops[0].size(), 4u * (n - 1));
  EXPECT_NE(testing::ReadText(folder_ + "/r.json")
                .find("\"border_loop\": " + std::to_string(border)),
            std::string::npos);
  // Named, the border is filled like any loop: no boundary is left.
  const Result all =
      RunWillmore("fill --input=" + folder_ + "/grid.obj --output=" + folder_ +
                      "/closed.obj --holes=0,1,2 --max_iterations=20",
                  folder_);
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_TRUE(BuildTopology(ReadMesh(folder_ + "/closed.obj")).is_closed());
}

// Without matplotlib (an interpreter that cannot import it, named by
// WILLMORE_PYTHON), --render and compare refuse in one line before any
// work and write nothing; an interpreter that fails while drawing puts the
// end of its log into the one-line error.
TEST_F(CliTest, RenderWithoutMatplotlibIsOneLineAndWritesNothing) {
  setenv("WILLMORE_PYTHON", "/bin/false", 1);
  const Result render = RunWillmore(
      "energy --input=" + folder_ + "/ico.obj --render=" + folder_ + "/e.png",
      folder_);
  const Result compare = RunWillmore("compare --input=" + folder_ +
                                         "/ico.obj --out_dir=" + folder_ +
                                         " --solvers=lbfgs --max_iterations=2",
                                     folder_);
  const std::string fake = folder_ + "/fakepy";
  testing::WriteText(fake,
                     "#!/bin/sh\nif [ \"$1\" = \"-c\" ]; then exit 0; fi\n"
                     "echo 'Traceback (most recent call last):' >&2\n"
                     "echo 'ValueError: boom' >&2\nexit 1\n");
  chmod(fake.c_str(), 0755);
  setenv("WILLMORE_PYTHON", fake.c_str(), 1);
  const Result failing = RunWillmore(
      "energy --input=" + folder_ + "/ico.obj --render=" + folder_ + "/f.png",
      folder_);
  unsetenv("WILLMORE_PYTHON");
  for (const Result* r : {&render, &compare}) {
    EXPECT_NE(r->status, 0);
    EXPECT_NE(r->err.find("needs python3 with matplotlib"), std::string::npos)
        << r->err;
    EXPECT_EQ(std::count(r->err.begin(), r->err.end(), '\n'), 1) << r->err;
  }
  EXPECT_FALSE(Exists(folder_ + "/e.png"));
  EXPECT_FALSE(Exists(folder_ + "/compare.json"));
  EXPECT_NE(failing.status, 0);
  EXPECT_NE(failing.err.find("f.png: matplotlib failed: Traceback (most "
                             "recent call last): | ValueError: boom"),
            std::string::npos)
      << failing.err;
  EXPECT_FALSE(Exists(folder_ + "/f.png"));
  EXPECT_FALSE(Exists(folder_ + "/f.png.tmp"));
}

// STL as input, with an upper-case extension: the corners of its facets are
// welded back into the 12 vertices of the icosahedron it was written from,
// and W matches the library's on the original mesh.
TEST_F(CliTest, StlInputWithAnUpperCaseExtension) {
  const TriangleMesh mesh = SubdividedIcosahedron(1);
  std::ostringstream stl;
  stl.precision(17);
  stl << "solid ico\n";
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    stl << "facet normal 0 0 0\nouter loop\n";
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d p = mesh.positions.col(mesh.triangles(c, f));
      stl << "vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    stl << "endloop\nendfacet\n";
  }
  stl << "endsolid ico\n";
  testing::WriteText(folder_ + "/ico.STL", stl.str());
  const Result r =
      RunWillmore("energy --input=" + folder_ + "/ico.STL", folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(JsonNumber(r.out, "vertices"), mesh.num_vertices()) << r.out;
  EXPECT_EQ(JsonNumber(r.out, "faces"), mesh.num_triangles());
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const double W = energy.Evaluate(mesh.positions);
  EXPECT_NEAR(JsonNumber(r.out, "W"), W, 1e-12 * W);
  EXPECT_NEAR(W, 4 * M_PI, 1e-12 * 4 * M_PI);  // 4 pi (2^1 - 1)
}

// Flags that no test ran before, each with a checked outcome.
TEST_F(CliTest, TimeLimitSelectionsSnapshotsAndSolverChoices) {
  TriangleMesh noisy = Icosphere(3);
  PerturbVertices(0.01, 2, &noisy);
  WriteMesh(folder_ + "/n.obj", noisy);
  // --max_time: a flow of 10^8 tiny steps ends TIME_LIMIT, exit 0.
  const Result timed = RunWillmore(
      "flow --input=" + folder_ + "/n.obj --output=" + folder_ +
          "/t.obj --integrator=forward-euler --dt=1e-9 --steps=100000000 "
          "--max_time=0.3",
      folder_);
  ASSERT_EQ(timed.status, 0) << timed.err;
  EXPECT_NE(timed.out.find("\"termination\":\"TIME_LIMIT\""), std::string::npos)
      << timed.out;
  // --snapshot_dir on success: every second accepted step is written.
  mkdir((folder_ + "/snaps").c_str(), 0755);
  const Result snapped =
      RunWillmore("flow --input=" + folder_ + "/n.obj --output=" + folder_ +
                      "/s.obj --integrator=semi-implicit --dt=1e-4 --steps=4 "
                      "--snapshot_every=2 --snapshot_dir=" +
                      folder_ + "/snaps",
                  folder_);
  ASSERT_EQ(snapped.status, 0) << snapped.err;
  EXPECT_TRUE(Exists(folder_ + "/snaps/step_000002.obj"));
  EXPECT_TRUE(Exists(folder_ + "/snaps/step_000004.obj"));
  EXPECT_EQ(ReadMesh(folder_ + "/snaps/step_000004.obj").positions,
            ReadMesh(folder_ + "/s.obj").positions);
  // --free_faces: the corners of faces 0 and 1 move, nothing else.
  testing::WriteText(folder_ + "/faces.txt", "0\n1\n");
  const Result faces =
      RunWillmore("restore --input=" + folder_ + "/n.obj --output=" + folder_ +
                      "/f.obj --free_faces=" + folder_ + "/faces.txt",
                  folder_);
  ASSERT_EQ(faces.status, 0) << faces.err;
  const TriangleMesh restored = ReadMesh(folder_ + "/f.obj");
  std::vector<char> corner(noisy.num_vertices(), 0);
  for (int f : {0, 1}) {
    for (int c = 0; c < 3; ++c) corner[noisy.triangles(c, f)] = 1;
  }
  int moved = 0;
  for (int v = 0; v < noisy.num_vertices(); ++v) {
    const bool changed = restored.positions.col(v) != noisy.positions.col(v);
    if (!corner[v]) {
      EXPECT_FALSE(changed) << v;
    }
    moved += changed;
  }
  EXPECT_GT(moved, 0);
  // --free_property: a PLY mask frees exactly the marked vertices.
  Eigen::VectorXd mask = Eigen::VectorXd::Zero(noisy.num_vertices());
  mask[5] = mask[6] = 1;
  WriteMesh(folder_ + "/m.ply", noisy, {{"mask", mask}});
  const Result marked =
      RunWillmore("restore --input=" + folder_ + "/m.ply --output=" + folder_ +
                      "/p.obj --free_property=mask",
                  folder_);
  ASSERT_EQ(marked.status, 0) << marked.err;
  const TriangleMesh masked = ReadMesh(folder_ + "/p.obj");
  for (int v = 0; v < noisy.num_vertices(); ++v) {
    if (mask[v] == 0) {
      EXPECT_EQ(masked.positions.col(v), noisy.positions.col(v)) << v;
    }
  }
  // --semi_implicit_solver=lu: the paper's scheme with LU takes the noisy
  // sphere to W below a thousandth of its start.
  const Result lu = RunWillmore(
      "minimize --input=" + folder_ + "/n.obj --output=" + folder_ +
          "/lu.obj --solver=semi-implicit --semi_implicit_solver=lu "
          "--max_iterations=60",
      folder_);
  ASSERT_EQ(lu.status, 0) << lu.err;
  const WillmoreEnergy energy(BuildTopology(noisy), EnergyOptions());
  EXPECT_LT(JsonNumber(lu.out, "W"), 1e-3 * energy.Evaluate(noisy.positions));
  // --norefine: the hexagon's hole patch gets no new vertex.
  WriteMesh(folder_ + "/hex.obj", SphericalHexagon(12, 5, 1.2));
  const Result plain =
      RunWillmore("fill --input=" + folder_ + "/hex.obj --output=" + folder_ +
                      "/h.obj --norefine",
                  folder_);
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(ReadMesh(folder_ + "/h.obj").num_vertices(),
            ReadMesh(folder_ + "/hex.obj").num_vertices());
  // --refine_density: a larger factor splits more, and a patch refined at
  // sqrt 3 has more new vertices than at the default sqrt 2.
  int added[2];
  for (int k = 0; k < 2; ++k) {
    const Result refined = RunWillmore(
        "fill --input=" + folder_ + "/hex.obj --output=" + folder_ + "/r.obj" +
            (k == 1 ? " --refine_density=1.7320508" : ""),
        folder_);
    ASSERT_EQ(refined.status, 0) << refined.err;
    added[k] = ReadMesh(folder_ + "/r.obj").num_vertices() -
               ReadMesh(folder_ + "/hex.obj").num_vertices();
  }
  EXPECT_GT(added[0], 0);
  EXPECT_GT(added[1], added[0]);
}

// A mixed boundary on a pipe with two loops: loop 0 free (closed at
// infinity), loop 1 fixed.  W is checked against an independent form:
// loop 0 closed by a real vertex 1e7 away, under the fixed convention (the
// error falls like 1 / distance).  minimize with --free_loops=0 moves loop
// 0 and holds loop 1 and its ring; restore takes the flag too.
TEST_F(CliTest, MixedBoundaryWithTwoLoops) {
  TriangleMesh pipe = TorusPipe(1, 0.3, 12, 24, 3);
  PerturbVertices(0.002, 8, &pipe);
  WriteMesh(folder_ + "/pipe.obj", pipe);
  const MeshTopology topology = BuildTopology(pipe);
  ASSERT_EQ(topology.num_boundary_loops(), 2);
  const Result r = RunWillmore(
      "energy --input=" + folder_ + "/pipe.obj --free_loops=0", folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  // Loop 0 closed by an apex far away: triangles (to, from, apex) across
  // its boundary edges keep the orientation.
  TriangleMesh closed = pipe;
  const std::vector<int>& loop = topology.boundary_loops[0];
  const int apex = pipe.num_vertices();
  closed.positions.conservativeResize(3, apex + 1);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int v : loop) centre += pipe.positions.col(v) / loop.size();
  closed.positions.col(apex) =
      centre + 1e7 * Eigen::Vector3d(0.3, 0.4, std::sqrt(0.75));
  const int old = closed.num_triangles();
  closed.triangles.conservativeResize(3, old + loop.size());
  for (size_t s = 0; s < loop.size(); ++s) {
    closed.triangles.col(old + s) =
        Eigen::Vector3i(loop[(s + 1) % loop.size()], loop[s], apex);
  }
  const WillmoreEnergy fixed_energy(BuildTopology(closed), EnergyOptions());
  const double independent = fixed_energy.Evaluate(closed.positions);
  EXPECT_NEAR(JsonNumber(r.out, "W"), independent, 1e-4 * independent) << r.out;
  const Result all_free = RunWillmore(
      "energy --input=" + folder_ + "/pipe.obj --boundary=free", folder_);
  EXPECT_GT(std::abs(JsonNumber(all_free.out, "W") - JsonNumber(r.out, "W")),
            1e-3);
  // minimize: loop 1 and the ring next to it stay, loop 0 moves.
  const Result m = RunWillmore("minimize --input=" + folder_ +
                                   "/pipe.obj --output=" + folder_ +
                                   "/m.obj --free_loops=0 --max_iterations=30",
                               folder_);
  ASSERT_EQ(m.status, 0) << m.err;
  const TriangleMesh moved = ReadMesh(folder_ + "/m.obj");
  const std::vector<char> held =
      FixedBoundaryVertices(topology, 1, {true, false});
  int loop0_moved = 0;
  for (int v = 0; v < pipe.num_vertices(); ++v) {
    const bool changed = moved.positions.col(v) != pipe.positions.col(v);
    if (held[v]) {
      EXPECT_FALSE(changed) << v;
    }
    if (topology.loop_of_vertex[v] == 0) loop0_moved += changed;
  }
  EXPECT_GT(loop0_moved, 0);
  EXPECT_LT(JsonNumber(m.out, "W"), JsonNumber(r.out, "W"));
  // restore: the selection under the same mixed convention, W minimised
  // over its free positions (along the normals from the fair of the region,
  // the default, W need not come below the input's).
  const Eigen::Vector3d near_loop0 = pipe.positions.col(loop[0]);
  const Result restore =
      RunWillmore("restore --along_normals=false --input=" + folder_ +
                      "/pipe.obj "
                      "--output=" +
                      folder_ + "/r.obj --free_loops=0 --free_sphere=" +
                      std::to_string(near_loop0.x()) + "," +
                      std::to_string(near_loop0.y()) + "," +
                      std::to_string(near_loop0.z()) + ",0.5",
                  folder_);
  ASSERT_EQ(restore.status, 0) << restore.err;
  EXPECT_LT(JsonNumber(restore.out, "W"), JsonNumber(r.out, "W"));
}

// --repair through the command line, --sparse_backend, --metric_strength
// and compare's --run_time, each with its effect checked.
TEST_F(CliTest, RepairBackendMetricAndRunTimeTakeEffect) {
  // A hexagon fan with one triangle reversed: re-oriented, said on stderr,
  // to the same W as the consistent fan, with or without --repair.
  TriangleMesh fan = RegularPolygonFan(6);
  fan.positions(2, 6) = 0.3;  // lift the centre: W > 0
  WriteMesh(folder_ + "/good.off", fan);
  std::swap(fan.triangles(1, 2), fan.triangles(2, 2));
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << fan.num_vertices() << " " << fan.num_triangles() << " 0\n";
  for (int v = 0; v < fan.num_vertices(); ++v)
    off << fan.positions(0, v) << " " << fan.positions(1, v) << " "
        << fan.positions(2, v) << "\n";
  for (int f = 0; f < fan.num_triangles(); ++f)
    off << "3 " << fan.triangles(0, f) << " " << fan.triangles(1, f) << " "
        << fan.triangles(2, f) << "\n";
  testing::WriteText(folder_ + "/flipped.off", off.str());
  const Result reoriented =
      RunWillmore("energy --input=" + folder_ + "/flipped.off", folder_);
  ASSERT_EQ(reoriented.status, 0) << reoriented.err;
  EXPECT_NE(reoriented.err.find("flipped.off: re-oriented 1 faces"),
            std::string::npos)
      << reoriented.err;
  const Result repaired = RunWillmore(
      "energy --input=" + folder_ + "/flipped.off --repair", folder_);
  ASSERT_EQ(repaired.status, 0) << repaired.err;
  const Result good =
      RunWillmore("energy --input=" + folder_ + "/good.off", folder_);
  EXPECT_GT(JsonNumber(good.out, "W"), 0.01);
  EXPECT_NEAR(JsonNumber(repaired.out, "W"), JsonNumber(good.out, "W"), 1e-12);
  EXPECT_NEAR(JsonNumber(reoriented.out, "W"), JsonNumber(good.out, "W"),
              1e-12);
  // --sparse_backend=eigen: dogleg still lowers W tenfold.  Not under the
  // sanitizers: there AddressSanitizer reports an invalid free inside the
  // prebuilt Ceres's EIGEN_SPARSE Cholesky (Debian's libceres.a, built
  // without the sanitizers); valgrind finds nothing in the Release build.
  TriangleMesh noisy = SubdividedIcosahedron(2);
  PerturbVertices(0.01, 5, &noisy);
  WriteMesh(folder_ + "/n.obj", noisy);
  const WillmoreEnergy energy(BuildTopology(noisy), EnergyOptions());
  const double start = energy.Evaluate(noisy.positions);
#ifndef WILLMORE_UNDER_SANITIZERS
  const Result eigen = RunWillmore(
      "minimize --input=" + folder_ + "/n.obj --output=" + folder_ +
          "/e.obj --solver=dogleg --sparse_backend=eigen --max_iterations=30",
      folder_);
  ASSERT_EQ(eigen.status, 0) << eigen.err;
  EXPECT_LT(JsonNumber(eigen.out, "W"), 0.1 * start);
#endif
  // --metric_strength changes the preconditioned flow's steps.
  double W[2];
  for (int k = 0; k < 2; ++k) {
    const Result flow =
        RunWillmore("flow --input=" + folder_ + "/n.obj --output=" + folder_ +
                        "/p.obj --integrator=preconditioned-gradient --dt=1e-4 "
                        "--steps=5 --metric_strength=" +
                        std::string(k == 0 ? "1" : "10"),
                    folder_);
    ASSERT_EQ(flow.status, 0) << flow.err;
    W[k] = JsonNumber(flow.out, "W");
    EXPECT_LT(W[k], start);
  }
  EXPECT_NE(W[0], W[1]);
  // --run_time caps each run of compare: steepest descent on ico4 takes
  // far longer than 0.3 s and ends TIME_LIMIT.
  WriteMesh(folder_ + "/ico4.obj", SubdividedIcosahedron(4));
  const Result timed = RunWillmore(
      "compare --input=" + folder_ + "/ico4.obj --out_dir=" + folder_ +
          " --solvers=steepest --max_iterations=100000000 --run_time=0.3",
      folder_);
  ASSERT_EQ(timed.status, 0) << timed.err;
  EXPECT_NE(testing::ReadText(folder_ + "/compare.json")
                .find("\"termination\": \"TIME_LIMIT\""),
            std::string::npos);
}

// In a log or a pipe (stderr here is a file), a solve writes its first
// iteration, a line a second and its last, not a line an iteration; -v=1
// asks for every one.
TEST_F(CliTest, ProgressInALogIsALineASecondAndEveryIterationWithV) {
  auto count = [](const std::string& text, const std::string& word) {
    int n = 0;
    for (size_t at = text.find(word); at != std::string::npos;
         at = text.find(word, at + 1))
      ++n;
    return n;
  };
  const std::string run = "minimize --input=" WILLMORE_DATA_DIR
                          "/ico4.obj --solver=lbfgs --max_iterations=30 "
                          "--relax_rounds=0 "
                          "--output=" +
                          folder_ + "/out.off";
  const Result quiet = RunWillmore(run, folder_);
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_NE(quiet.out.find("\"iterations\":30,"), std::string::npos);
  EXPECT_NE(quiet.err.find("] iteration 0: W "), std::string::npos);
  EXPECT_NE(quiet.err.find("] iteration 30: W "), std::string::npos);
  EXPECT_LT(count(quiet.err, "] iteration "), 31) << quiet.err;
  const Result verbose = RunWillmore(run + " -v=1", folder_);
  ASSERT_EQ(verbose.status, 0) << verbose.err;
  EXPECT_EQ(count(verbose.err, "] iteration "), 31) << verbose.err;
}

// Flags may come before the command word, a flagfile too: the same run as
// with them after it.
TEST_F(CliTest, FlagsBeforeTheCommandWork) {
  testing::WriteText(folder_ + "/e.flags",
                     "--input=" + folder_ + "/hexagon.off\n--boundary=free\n");
  const Result before =
      RunWillmore("--flagfile=" + folder_ + "/e.flags energy", folder_);
  const Result after =
      RunWillmore("energy --flagfile=" + folder_ + "/e.flags", folder_);
  ASSERT_EQ(before.status, 0) << before.err;
  EXPECT_EQ(before.out, after.out);
  EXPECT_NE(before.out.find("\"boundary\":\"free\""), std::string::npos);
  const Result mixed = RunWillmore(
      "--boundary=free energy --input=" + folder_ + "/hexagon.off", folder_);
  EXPECT_EQ(mixed.out, after.out) << mixed.err;
}

TEST_F(CliTest, FlagfilePathsResolveAgainstTheProjectRoot) {
  // configs/X.flags names data/... and out/...: they resolve against the
  // folder above configs/, from any working directory.
  const std::string root = folder_ + "/project";
  mkdir(root.c_str(), 0755);
  mkdir((root + "/configs").c_str(), 0755);
  mkdir((root + "/data").c_str(), 0755);
  mkdir((root + "/out").c_str(), 0755);
  WriteMesh(root + "/data/hexagon.off", RegularPolygonFan(6));
  testing::WriteText(root + "/configs/e.flags",
                     "--input=data/hexagon.off\n--per_vertex=out/w.ply\n");
  const Result r =
      RunWillmore("energy --flagfile=" + root + "/configs/e.flags", folder_);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Exists(root + "/out/w.ply"));
}

TEST_F(CliTest, EveryShippedConfigParses) {
  // Each config's flags exist and apply to its command (the command is on
  // the config's usage line); --help stops before any work.
  for (const char* config : {"sphere",
                             "sphere-newton",
                             "cathead-fixed",
                             "cathead-free",
                             "torus",
                             "pipe",
                             "shark-fill",
                             "elephant-fill",
                             "hexagon-hole-fill",
                             "sphere-hole-fill",
                             "spot-restore",
                             "bunny-restore",
                             "bunny-denoise",
                             "angel-denoise",
                             "elephant-denoise",
                             "compare-ico4",
                             "klein-bottle",
                             "rbc",
                             "rbc-through-cones",
                             "clifford"}) {
    const std::string path =
        std::string(WILLMORE_DATA_DIR) + "/../configs/" + config + ".flags";
    std::ifstream in(path);
    ASSERT_TRUE(in.good()) << path;
    std::string line, command;
    while (std::getline(in, line) && command.empty()) {
      const size_t at = line.find("build/willmore ");
      if (at != std::string::npos) {
        std::stringstream words(line.substr(at + 15));
        words >> command;
      }
    }
    ASSERT_FALSE(command.empty()) << path;
    const Result r = RunWillmore(
        command + " --flagfile=" + path + " --max_time=-1", folder_);
    // A bad --max_time is refused after the flags were checked, before any
    // work: so every flag of the config was accepted.
    EXPECT_NE(r.status, 0) << config;
    EXPECT_NE(r.err.find("--max_time must be >= 0"), std::string::npos)
        << config << ": " << r.err;
  }
}

bool IsPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in.gcount() == 8 && std::string(magic + 1, 3) == "PNG";
}

TEST_F(CliTest, CompareRunsEverySolverFromTheSameStart) {
  // The icosahedron split twice (162 vertices): the table has one row per
  // run and the plots exist (that every run starts from the same positions
  // and its time to the target are checked in solver_test.cc).
  TriangleMesh ico = Icosahedron();
  for (int i = 0; i < 2; ++i) ico = SubdivideMidpoint(ico);
  WriteMesh(folder_ + "/ico2.obj", ico);
  const std::string out = folder_ + "/cmp";
  const Result r = RunWillmore(
      "compare --input=" + folder_ + "/ico2.obj --out_dir=" + out +
          " --solvers=semi-implicit,dogleg,gradient-ncg,backward-euler"
          " --residuals=chord,scalar --max_iterations=20 --target_W=1e-6",
      folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream md(out + "/compare.md");
  std::stringstream table;
  table << md.rdbuf();
  for (const char* row :
       {"| semi-implicit | - |", "| dogleg | chord |", "| dogleg | scalar |",
        "| gradient-ncg | - |", "| backward-euler | chord |",
        "| backward-euler | scalar |"}) {
    EXPECT_NE(table.str().find(row), std::string::npos) << row;
  }
  std::ifstream json(out + "/compare.json");
  std::stringstream text;
  text << json.rdbuf();
  // One "residual" key a run ("solver" also names the stages of a run
  // that handed over to newton).
  size_t runs = 0;
  for (size_t at = 0;
       (at = text.str().find("\"residual\":", at)) != std::string::npos; ++at) {
    ++runs;
  }
  EXPECT_EQ(runs, 6u);
  EXPECT_TRUE(IsPng(out + "/compare.png"));
  EXPECT_TRUE(IsPng(out + "/iterations.png"));
}

TEST_F(CliTest, RenderWritesAPicture) {
  const Result r = RunWillmore(
      "minimize --input=" + folder_ + "/hexagon.off --output=" + folder_ +
          "/m.obj --boundary=free --render=" + folder_ +
          "/m.png --render_before",
      folder_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(IsPng(folder_ + "/m.png"));
  const Result bad = RunWillmore("minimize --input=" + folder_ +
                                     "/hexagon.off --output=" + folder_ +
                                     "/n.obj --render=" + folder_ + "/m.jpg",
                                 folder_);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("must end in .png"), std::string::npos) << bad.err;
  EXPECT_FALSE(Exists(folder_ + "/n.obj"));
}

TEST_F(CliTest, FlagfileWorks) {
  testing::WriteText(folder_ + "/e.flags",
                     "--input=" + folder_ + "/hexagon.off\n--boundary=free\n");
  const Result r =
      RunWillmore("energy --flagfile=" + folder_ + "/e.flags", folder_);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"boundary\":\"free\""), std::string::npos);
}

}  // namespace
}  // namespace willmore
