"""The Python module against independent values: the command line's report,
finite differences, the round sphere, and the command line's refusals.

Run by ctest (tests/CMakeLists.txt) with PYTHONPATH at build/python and
WILLMORE_EXECUTABLE naming the command-line program.
"""

import json
import math
import os
import signal
import subprocess
import sys
import threading

import numpy as np
import pytest

import willmore

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "data")
SHARED = os.path.join(HERE, "..", "..", "..", "shared", "meshes")
EXECUTABLE = os.environ.get("WILLMORE_EXECUTABLE", "build/willmore")


def shared(name):
    path = os.path.join(SHARED, name)
    if not os.path.exists(path):
        pytest.skip(f"{path} is absent")
    return path


def cli_energy(path):
    out = subprocess.run([EXECUTABLE, "energy", f"--input={path}"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.mark.parametrize("name", ["spot.obj", "bob_small.off", "torus.obj",
                                  "elephant-with-holes.off", "hemisphere.off"])
def test_energy_matches_the_command_line(name):
    path = shared(name)
    V, F = willmore.read_mesh(path)
    ours = willmore.energy(V, F)
    theirs = cli_energy(path)
    for key in ("vertices", "faces", "interior_edges", "boundary_edges",
                "boundary_loops", "boundary", "cocircular_edges"):
        assert ours[key] == theirs[key], key
    for key in ("W", "W_bobenko", "min_beta", "shortest_edge", "median_edge"):
        assert ours[key] == pytest.approx(theirs[key], rel=1e-12, abs=1e-12)


def test_energy_vanishes_on_inscribed_delaunay_meshes_only():
    # W = 0 exactly when every diamond is cocircular up to the Delaunay
    # condition: a convex mesh inscribed in a sphere.  The icosphere pushed
    # onto the sphere and the octahedron are; the octahedron stretched along
    # z is not.
    V, F = willmore.read_mesh(os.path.join(DATA, "ico4.obj"))
    V = V / np.linalg.norm(V, axis=1, keepdims=True)
    assert willmore.energy(V, F)["W"] < 1e-9
    octahedron_V = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0],
                             [0, 0, 1], [0, 0, -1]], float)
    octahedron_F = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                             [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    assert abs(willmore.energy(octahedron_V, octahedron_F)["W"]) < 1e-12
    stretched = octahedron_V * [1, 1, 2]
    assert willmore.energy(stretched, octahedron_F)["W"] > 0.1


def test_gradient_matches_central_differences():
    V, F = willmore.read_mesh(shared("bob_small.off"))
    G = willmore.gradient(V, F)
    assert G.shape == V.shape
    rng = np.random.default_rng(7)
    h = 1e-6
    for v, c in zip(rng.integers(0, V.shape[0], 12), rng.integers(0, 3, 12)):
        plus, minus = V.copy(), V.copy()
        plus[v, c] += h
        minus[v, c] -= h
        difference = (willmore.energy(plus, F)["W"] -
                      willmore.energy(minus, F)["W"]) / (2 * h)
        assert G[v, c] == pytest.approx(difference, rel=1e-5, abs=1e-5)


def test_ico4_is_minimised_to_the_round_sphere():
    V, F = willmore.read_mesh(os.path.join(DATA, "ico4.obj"))
    before = willmore.energy(V, F)["W"]
    V2, report = willmore.minimize(V, F)
    assert V2.shape == V.shape
    assert report["termination"] in ("CONVERGENCE", "TARGET_REACHED")
    W = willmore.energy(V2, F)["W"]
    assert W < 1e-7 < before
    assert report["final_W"] == pytest.approx(W, abs=1e-12)
    # The result is a round sphere: every vertex at one distance from the
    # centre.
    radii = np.linalg.norm(V2 - V2.mean(axis=0), axis=1)
    assert radii.std() / radii.mean() < 1e-4
    # LBFGS from the scaled inverse Hessian gets there too.
    V3, scaled = willmore.minimize(V, F, solver="preconditioned-lbfgs",
                                   lbfgs_scaling=True)
    assert willmore.energy(V3, F)["W"] < 1e-7


def test_newton_reaches_a_critical_point_to_machine_precision():
    V, F = willmore.read_mesh(os.path.join(DATA, "ico4.obj"))
    g0 = np.linalg.norm(willmore.gradient(V, F))
    V2, report = willmore.minimize(V, F, solver="newton")
    assert report["termination"] == "CONVERGENCE"
    assert willmore.energy(V2, F)["W"] < 1e-12
    # |grad W| of the result against the start's, from the module's own
    # gradient: a critical point to roundoff.
    assert np.linalg.norm(willmore.gradient(V2, F)) < 1e-10 * g0


def test_lm_hands_over_to_newton_and_reaches_the_round_sphere():
    V, F = willmore.read_mesh(os.path.join(DATA, "ico4.obj"))
    V2, report = willmore.minimize(V, F, solver="lm", max_iterations=40)
    assert willmore.energy(V2, F)["W"] < 1e-7
    assert [s["solver"] for s in report["stages"]] == ["lm (chord)", "newton"]
    assert report["stages"][1]["first_iteration"] > 0
    # The trust region alone is far off after the iterations lm spent on
    # the chord residual before newton took over (it hands over after 2).
    V3, alone = willmore.minimize(V, F, solver="lm", max_iterations=3,
                                  newton_hand_over=False)
    assert "stages" not in alone
    assert willmore.energy(V3, F)["W"] > 10.0


def test_lbfgs_rank_is_passed_and_checked():
    V, F = willmore.read_mesh(os.path.join(DATA, "ico4.obj"))
    # Two pairs instead of 20: still to the round sphere, in more iterations
    # than the default's 30.
    V2, report = willmore.minimize(V, F, solver="preconditioned-lbfgs",
                                   lbfgs_rank=2, max_iterations=400)
    assert willmore.energy(V2, F)["W"] < 1e-6
    _, default = willmore.minimize(V, F, solver="preconditioned-lbfgs",
                                   max_iterations=400)
    assert report["iterations"] > default["iterations"]
    with pytest.raises(ValueError, match="LBFGS rank"):
        willmore.minimize(V, F, lbfgs_rank=-1)


def test_minimize_among_surfaces_of_revolution():
    # The red blood cell's axisymmetric start: area and volume held, the
    # result still of revolution (every vertex of a ring at one distance
    # from the axis and one height), W lower, and thinner on the axis than
    # at its thickest (the discocyte's dimple).
    V, F = willmore.read_mesh(os.path.join(DATA, "oblate-062-revolution.off"))
    before = willmore.energy(V, F)
    V2, report = willmore.minimize(V, F, symmetry="revolution",
                                   keep_area=True, keep_volume=True,
                                   max_iterations=6000)
    assert report["termination"] == "CONVERGENCE"
    assert willmore.energy(V2, F)["W"] < 0.6 * before["W"]
    assert report["constraints"]["relative_violation"] < 1e-8
    centre = V2[:, :2].mean(axis=0)
    rho = np.linalg.norm(V2[:, :2] - centre, axis=1)
    middle = 0.5 * (V2[:, 2].max() + V2[:, 2].min())
    thickness = 2 * np.abs(V2[:, 2] - middle)
    assert thickness[rho < 1e-9].max() < 0.6 * thickness.max()
    with pytest.raises(ValueError, match="symmetry"):
        willmore.minimize(V, F, symmetry="mirror")
    ico, ico_faces = willmore.read_mesh(os.path.join(DATA, "ico4.obj"))
    with pytest.raises(ValueError, match="not a mesh of revolution"):
        willmore.minimize(ico, ico_faces, symmetry="revolution")


def test_fill_read_and_write_round_trip(tmp_path):
    V, F = willmore.read_mesh(os.path.join(DATA, "sphere-hole.off"))
    assert willmore.energy(V, F)["boundary_loops"] == 1
    V2, F2, report = willmore.fill(V, F)
    assert report["termination"] == "CONVERGENCE"
    assert len(report["holes"]) == 1
    assert (V2[:V.shape[0]] == V).all() and (F2[:F.shape[0]] == F).all()
    # The cap of the unit sphere comes back onto it.
    new = V2[V.shape[0]:]
    assert np.abs(np.linalg.norm(new, axis=1) - 1).max() < 1e-2
    path = str(tmp_path / "filled.obj")
    willmore.write_mesh(path, V2, F2)
    V3, F3 = willmore.read_mesh(path)
    assert (V3 == V2).all() and (F3 == F2).all()
    assert willmore.energy(V3, F3)["boundary_loops"] == 0
    # Chosen on known patches of the sphere: W is kept, the same fill.
    V4, F4, chosen = willmore.fill(V, F, choose=True)
    assert not chosen["filled_by_fair"] and not report["filled_by_fair"]
    assert (V4 == V2).all() and (F4 == F2).all()
    # Known holes cut into the sphere come closer at the denser factor, so
    # the cap is refined at it: more new vertices than without the test,
    # and closer to the sphere in the middle of its triangles.
    assert report["refined_denser"]
    V5, F5, sparse = willmore.fill(V, F, denser_density=0)
    assert not sparse["refined_denser"] and V2.shape[0] > V5.shape[0]

    def centroid_gap(V_, F_):
        added = F_[F.shape[0]:]
        return np.abs(np.linalg.norm(V_[added].mean(axis=1), axis=1) - 1).mean()
    assert centroid_gap(V2, F2) < 0.8 * centroid_gap(V5, F5)
    # A larger density factor splits more: more new vertices, still on the
    # sphere; bad factors and margins are refused.
    V6, F6, _ = willmore.fill(V, F, refine_density=3 ** 0.5, denser_density=0)
    assert V6.shape[0] > V5.shape[0]
    assert np.abs(np.linalg.norm(V6[V.shape[0]:], axis=1) - 1).max() < 1e-2
    with pytest.raises(ValueError, match="refine_density"):
        willmore.fill(V, F, refine_density=0)
    with pytest.raises(ValueError, match="denser_density"):
        willmore.fill(V, F, denser_density=-1)
    for margin in (0, 1.5):
        with pytest.raises(ValueError, match="denser_margin"):
            willmore.fill(V, F, denser_margin=margin)


def test_fill_welds_the_points_a_hole_loop_passes_twice():
    V, F = willmore.read_mesh(os.path.join(DATA, "elephant-with-holes.off"))
    _, first = np.unique(V, axis=0, return_index=True)
    repeated = V.shape[0] - first.size
    V2, F2, report = willmore.fill(V, F)
    assert sum(h["welded_vertices"] for h in report["holes"]) == repeated == 65
    index = np.array(report["output_index"])
    assert index.shape == (V.shape[0],)
    # Each input row lands on a row at its own position; the copies on
    # their kept vertex's.
    assert (V2[index] == V).all()
    assert np.unique(index).size == V.shape[0] - repeated
    V3, _, kept = willmore.fill(V, F, weld_pinches=False)
    assert kept["output_index"] == list(range(V.shape[0]))
    assert (V3[:V.shape[0]] == V).all()
    # The welded fill's fairing ends on its tolerance; the unwelded one's
    # (left to its progress rule) does too, so neither falls back.
    assert report["fell_back_along_normals"] is False
    assert kept["fell_back_along_normals"] is False


def test_fill_keeps_its_triangles_where_the_fairing_collapses():
    # The bunny scan's five holes: the fairing over free positions stops at
    # the collapse guard (0.22 degrees).  By default it goes on in rounds
    # that keep every patch triangle above half the start's smallest angle;
    # without them the patches are faired along the normals instead.
    V, F = willmore.read_mesh(shared("stanford-bunny-zipper.obj"))

    def smallest(V2, F2):
        patch = F2[F.shape[0]:]
        a, b, c = V2[patch[:, 0]], V2[patch[:, 1]], V2[patch[:, 2]]

        def angle(p, q, r):
            u, v = q - p, r - p
            return np.degrees(np.arctan2(
                np.linalg.norm(np.cross(u, v), axis=1), (u * v).sum(axis=1)))
        return np.minimum(np.minimum(angle(a, b, c), angle(b, c, a)),
                          angle(c, a, b)).min()
    V0, F0, _ = willmore.fill(V, F, fair=False, choose=False)
    V1, F1, report = willmore.fill(V, F, choose=False)
    assert report["termination"] == "CONVERGENCE"
    assert report["fell_back_along_normals"] is False
    assert smallest(V1, F1) >= 0.5 * smallest(V0, F0)
    V2, F2, report = willmore.fill(V, F, relax_rounds=0, choose=False)
    assert report["fell_back_along_normals"] is True
    assert report["termination"] == "CONVERGENCE"
    assert smallest(V2, F2) > 5
    with pytest.raises(ValueError):
        willmore.fill(V, F, relax_rounds=-1)


def test_denoise_halves_the_noise_of_a_sphere_and_keeps_its_volume():
    V, F = willmore.read_mesh(os.path.join(DATA, "ico4.obj"))
    V = V / np.linalg.norm(V, axis=1, keepdims=True)
    rng = np.random.default_rng(3)
    noisy = V * (1 + 0.005 * rng.standard_normal((V.shape[0], 1)))
    V2, report = willmore.denoise(noisy, F)
    error = lambda X: np.abs(np.linalg.norm(X, axis=1) - 1).mean()
    assert error(V2) < 0.5 * error(noisy)
    assert report["volume_after"] == pytest.approx(report["volume_before"],
                                                   rel=1e-9)
    # The icosphere is Delaunay: nothing to flip, and turning the flips off
    # gives the same result.
    assert report["flipped_edges"] == 0
    V3, _ = willmore.denoise(noisy, F, flip_edges=False)
    assert np.array_equal(V2, V3)
    # The input relaxed first: its volume is still the one held.
    V4, report = willmore.denoise(noisy, F, relax_input=3)
    assert report["volume_after"] == pytest.approx(
        abs(np.einsum("ij,ij->i", noisy[F[:, 0]],
                      np.cross(noisy[F[:, 1]], noisy[F[:, 2]])).sum()) / 6,
        rel=1e-9)
    assert error(V4) < 0.5 * error(noisy)
    with pytest.raises(ValueError):
        willmore.denoise(noisy, F, relax_input=-1)


def test_restore_moves_only_the_selection():
    V, F = willmore.read_mesh(os.path.join(DATA, "ico4.obj"))
    V = V / np.linalg.norm(V, axis=1, keepdims=True)
    free = np.linalg.norm(V - [0, 0, 1], axis=1) < 0.4
    damaged = V.copy()
    damaged[free] *= 1.1
    V2, report = willmore.restore(damaged, F, free)
    assert (V2[~free] == damaged[~free]).all()
    before = np.abs(np.linalg.norm(damaged[free], axis=1) - 1).mean()
    after = np.abs(np.linalg.norm(V2[free], axis=1) - 1).mean()
    assert after < 0.2 * before
    # Chosen on known patches of the same sphere: the Willmore patch (the
    # round sphere is a Willmore surface), closer there than either fair.
    errors = [c["patch_error"] for c in report["candidates"]]
    assert report["patches"] == 4 and len(errors) == 6
    chosen = report["candidates"][report["chosen"]]
    assert chosen["scale"] == float("inf") and chosen["start"] == "cotan"
    assert errors[report["chosen"]] == min(errors)
    # A short flow from the cotangent fair stops short of the sphere (a
    # Willmore surface), and the uniform fair's patch comes back onto it too.
    V3, _ = willmore.restore(damaged, F, free, scale=0.5)
    short = np.abs(np.linalg.norm(V3[free], axis=1) - 1).mean()
    assert after < short < before
    V4, _ = willmore.restore(damaged, F, free, start="uniform")
    assert np.abs(np.linalg.norm(V4[free], axis=1) - 1).mean() < 0.2 * before
    with pytest.raises(ValueError):
        willmore.restore(damaged, F, free, relax=-1)


def test_flow_lowers_W():
    V, F = willmore.read_mesh(shared("bob_small.off"))
    V2, report = willmore.flow(V, F, steps=5, dt=1e-3)
    assert report["final_W"] < report["initial_W"]
    assert willmore.energy(V2, F)["W"] == pytest.approx(report["final_W"])


def test_flow_cuts_back_steps_that_would_raise_W():
    V, F = willmore.read_mesh(os.path.join(DATA, "spot.obj"))
    _, controlled = willmore.flow(V, F, steps=10, dt=1e-2)
    # A rejected step records the state it started from, so W never rises.
    trace = controlled["trace_W"]
    assert all(b <= a for a, b in zip(trace, trace[1:]))
    assert controlled["final_W"] < 0.8 * controlled["initial_W"]
    _, every = willmore.flow(V, F, steps=10, dt=1e-2, step_control=False)
    assert max(every["trace_W"]) > 2 * every["initial_W"]


def smallest_angle_degrees(V, F):
    angles = []
    for c in range(3):
        a, b, d = V[F[:, c]], V[F[:, (c + 1) % 3]], V[F[:, (c + 2) % 3]]
        u, w = b - a, d - a
        cos = np.sum(u * w, 1) / (np.linalg.norm(u, axis=1) *
                                  np.linalg.norm(w, axis=1))
        angles.append(np.degrees(np.arccos(np.clip(cos, -1, 1))))
    return float(np.min(angles))


def test_flow_relaxes_the_mesh_once_its_triangles_degrade():
    V, F = willmore.read_mesh(os.path.join(DATA, "elephant.off"))
    start = smallest_angle_degrees(V, F)  # 30.0
    plain, _ = willmore.flow(V, F, steps=10, dt=1e-2, relax_iterations=0)
    relaxed, report = willmore.flow(V, F, steps=10, dt=1e-2)
    assert smallest_angle_degrees(plain, F) < 0.5 * start
    assert smallest_angle_degrees(relaxed, F) > 0.5 * start
    assert report["final_W"] < willmore.energy(plain, F)["W"]


def test_minimize_at_fixed_area_and_volume_holds_them():
    V, F = willmore.read_mesh(os.path.join(DATA, "prolate-080.off"))
    V2, report = willmore.minimize(V, F, keep_area=True, keep_volume=True,
                                   max_iterations=30)
    c = report["constraints"]
    assert c["area"] == pytest.approx(c["target_area"], rel=1e-10)
    assert c["volume"] == pytest.approx(c["target_volume"], rel=1e-10)
    assert c["reduced_volume"] == pytest.approx(0.8, rel=1e-9)
    assert report["final_W"] < report["initial_W"]
    _, flowed = willmore.flow(V, F, steps=3, dt=1e-5, reduced_volume=0.75)
    assert flowed["constraints"]["reduced_volume"] == pytest.approx(0.75,
                                                                     rel=1e-10)
    with pytest.raises(ValueError, match="reduced volume must lie"):
        willmore.minimize(V, F, reduced_volume=1.5)


def test_minimize_through_cone_points_reports_W_itself():
    V, F = willmore.read_mesh(os.path.join(DATA, "prolate-080.off"))
    V2, report = willmore.minimize(V, F, keep_area=True, keep_volume=True,
                                   kink_radius=0.03, max_iterations=10)
    assert report["final_W"] == pytest.approx(willmore.energy(V2, F)["W"],
                                              rel=1e-12)
    assert report["final_W"] < report["initial_W"]
    c = report["constraints"]
    assert c["volume"] == pytest.approx(c["target_volume"], rel=1e-10)
    with pytest.raises(ValueError, match="kink"):
        willmore.minimize(V, F, kink_radius=0.03, solver="dogleg")
    with pytest.raises(ValueError, match="kink radius"):
        willmore.minimize(V, F, kink_radius=0.7)


def test_non_orientable_meshes_are_taken_where_no_orientation_is_needed():
    path = os.path.join(DATA, "klein-bottle.off")
    V, F = willmore.read_mesh(path)
    assert willmore.energy(V, F)["W"] == pytest.approx(cli_energy(path)["W"],
                                                       rel=1e-12)
    V2, report = willmore.minimize(V, F, max_iterations=20)
    assert report["final_W"] < report["initial_W"]
    with pytest.raises(ValueError, match="needs an orientation"):
        willmore.denoise(V, F)


@pytest.mark.parametrize("V, F, message", [
    (np.zeros((3, 2)), np.array([[0, 1, 2]]), "V must be n x 3"),
    (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float), np.array([[0, 1, 5]]),
     r"^\(V, F\): "),
    (np.array([[0, 0, 0], [1, 0, 0], [math.nan, 1, 0]], float),
     np.array([[0, 1, 2]]), "non-finite coordinate"),
    (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], float),
     np.array([[0, 1, 2], [0, 1, 3], [0, 1, 4]]), r"^\(V, F\): "),
])
def test_bad_meshes_raise_value_error(V, F, message):
    with pytest.raises(ValueError, match=message):
        willmore.energy(V, F)


def test_bad_options_raise_value_error():
    V, F = willmore.read_mesh(os.path.join(DATA, "ico4.obj"))
    with pytest.raises(ValueError, match="unknown solver"):
        willmore.minimize(V, F, solver="newton-raphson")
    with pytest.raises(ValueError, match="boundary must be"):
        willmore.energy(V, F, boundary="sticky")
    with pytest.raises(ValueError, match="no hole"):
        willmore.fill(V, F)
    with pytest.raises(ValueError, match="entries for"):
        willmore.restore(V, F, np.ones(3, bool))
    with pytest.raises(ValueError, match="no vertex is free"):
        willmore.restore(V, F, np.zeros(V.shape[0], bool))
    # Every vertex of a closed mesh free: nothing to rebuild the region
    # from (the fair would put every vertex at the origin).
    with pytest.raises(ValueError, match="2562 vertices with no held vertex"):
        willmore.restore(V, F, np.ones(V.shape[0], bool))
    with pytest.raises(ValueError, match="start must be cotan or uniform"):
        willmore.restore(V, F, np.ones(V.shape[0], bool), start="harmonic")
    with pytest.raises(ValueError, match="restoration scale must be >= 0"):
        willmore.restore(V, F, np.ones(V.shape[0], bool), scale=-1)
    with pytest.raises(ValueError, match="choose picks the start"):
        willmore.restore(V, F, np.ones(V.shape[0], bool), scale=3, choose=True)
    with pytest.raises(ValueError, match="validation patches must be > 0"):
        willmore.restore(V, F, np.ones(V.shape[0], bool), patches=0)
    with pytest.raises(ValueError):
        willmore.read_mesh(os.path.join(HERE, "no-such-mesh.off"))


def test_a_long_solve_stops_on_ctrl_c():
    V, F = willmore.read_mesh(os.path.join(DATA, "ico4.obj"))
    rng = np.random.default_rng(1)
    V = V + 0.05 * rng.standard_normal(V.shape)
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        # Far more steps than 0.3 s allows.
        willmore.flow(V, F, integrator="forward-euler", dt=1e-9,
                      steps=10**8)
    timer.join()
    # Python's own handler is back.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_cut_holes_never_leaves_a_hole_touching_itself(tmp_path):
    # tools/cut_holes.py at seed 12 once cut the bunny so that a hole's
    # border passed twice through a vertex (two fans of faces left there),
    # which no manifold reader takes; such a centre is now drawn again.
    bunny = shared("stanford-bunny-zipper.obj")
    out = str(tmp_path / "holes.off")
    subprocess.run([sys.executable, os.path.join(HERE, "..", "..", "tools",
                                                 "cut_holes.py"), bunny, out,
                    "--holes=8", "--rings=3", "--seed=12"], check=True,
                   capture_output=True)
    V, F = willmore.read_mesh(out)
    V0, F0 = willmore.read_mesh(bunny)
    assert (willmore.energy(V, F)["boundary_loops"] ==
            willmore.energy(V0, F0)["boundary_loops"] + 8)
