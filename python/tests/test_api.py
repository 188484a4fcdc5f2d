"""Tests of the Python API beyond load and simulate: the kick model, the phase split and the
report, the designer and the scan, batches, progress reports and Ctrl-C, and dives as dicts.
Where the command line computes the same thing, the test holds the two to the same bytes."""

import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
import pytest

import salto

SOURCE = os.environ.get("SALTO_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("SALTO_CLI", "salto")
EXAMPLES = os.path.join(SOURCE, "examples")
DEFAULT = os.path.join(EXAMPLES, "default.yaml")
EXAMPLE_FILES = sorted(f for f in os.listdir(EXAMPLES) if f.endswith(".yaml"))

# The closed forms and the theory's quadratures agree to about 1e-12 (docs/theory-kick.md);
# the designer's RK4 kick estimate (400 steps) to about 1e-10.
kTheory = 1e-11
kEstimate = 1e-9


def run_cli(*args, check=True):
    return subprocess.run([CLI, *args], capture_output=True, text=True, check=check, timeout=300)


def cli_message(*args):
    """What the command line prints after "salto: " for a rejected request (exit status 2)."""
    r = run_cli(*args, check=False)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith("salto: ") and r.stderr.count("\n") == 1
    return r.stderr[len("salto: "):-1]


# ----------------------------------------------------------------------------------------------
# the kick model


def test_kick_of_the_one_armed_diver_is_the_papers_lemma():
    k = salto.kick()  # the preset's technique: right arm 180 -> 0 degrees, l = 1
    assert k.coordinates == ["right_arm_abduction"]
    assert list(k.before) == [math.pi] and list(k.after) == [0.0]
    assert k.planar and k.steady_start and k.twisting
    assert k.chi < 0  # lowering salto's right arm tilts L_B toward +z (docs/theory-kick.md)
    assert abs(k.chi - k.planar_tilt) < kTheory
    np.testing.assert_allclose(k.L_t, k.R @ k.L_s, atol=1e-15)
    np.testing.assert_allclose(k.L_t, [0, math.cos(k.chi), -math.sin(k.chi)], atol=kTheory)
    np.testing.assert_allclose(k.R @ k.R.T, np.eye(3), atol=1e-14)
    assert k.l == pytest.approx(1)
    assert k.E_s == pytest.approx(0.5 * k.L_s @ np.linalg.solve(k.I_s, k.L_s), rel=1e-14)
    assert k.rotation == pytest.approx(2 * k.E_t * k.T_t / k.l - k.S, rel=1e-14)
    assert k.orbit.family == "around_smallest" and k.orbit.period == k.T_t


def test_kick_corollaries_are_consistent():
    k = salto.kick()
    for n in [1, 2, 3]:
        m = k.pure_twisting_somersaults(n)
        # the pure twisting somersault: no stages 1 and 5, T_air = n T_t
        assert k.flight_time(m, n) == pytest.approx(n * k.T_t, rel=1e-13)
        assert k.pure_twisting_twists(m) == pytest.approx(n, rel=1e-13)
        assert 2 * math.pi * m == pytest.approx(k.somersault_angle(0, n), rel=1e-13)
        T = k.flight_time(1.5 + m, n)
        assert k.somersaults(T, n) == pytest.approx(1.5 + m, rel=1e-13)
        assert k.twists(T, 1.5 + m) == pytest.approx(n, rel=1e-12)
    with pytest.raises(ValueError):
        k.somersault_angle(0.1, -1)


def test_kick_scales_with_the_momentum_and_agrees_with_the_designers_estimate():
    k1 = salto.kick()
    k60 = salto.kick(momentum=[0, 60, 0])
    assert k60.l == 60
    assert k60.T_t * 60 == pytest.approx(k1.T_t, rel=1e-13)
    assert k60.E_t / 3600 == pytest.approx(k1.E_t, rel=1e-13)
    np.testing.assert_array_equal(k60.R, k1.R)
    estimate = salto.design(twists=1, flight_time=1.7).kick
    assert estimate.tilt == pytest.approx(-k1.chi, abs=kEstimate)
    assert estimate.period == pytest.approx(k1.T_t, rel=kEstimate)
    assert estimate.rotation == pytest.approx(k1.rotation, rel=kEstimate)


def test_kick_of_a_dive_is_its_first_move():
    k = salto.kick(DEFAULT)  # arm down in the first 0.25 s, from the take-off momentum
    assert list(k.before) == [math.pi] and list(k.after) == [0.0]
    assert list(k.L_s) == [0, 60, 0]
    same = salto.kick("one_arm_diver", momentum=[0, 60, 0])
    np.testing.assert_array_equal(k.R, same.R)
    assert k.T_t == same.T_t
    # the same shapes given three ways
    by_name = salto.kick(DEFAULT, before={"right_arm_abduction": math.pi}, after={})
    by_order = salto.kick(DEFAULT, before=[math.pi], after=[0])
    by_move = salto.kick(DEFAULT, moves=[("right_arm_abduction", 180, 0)])
    for other in [by_name, by_order, by_move]:
        np.testing.assert_array_equal(other.R, k.R)


def test_kick_of_the_human_is_not_planar_but_twists():
    k = salto.kick("human")
    assert not k.planar and math.isnan(k.chi) and k.twisting
    i = k.coordinates.index("left_shoulder_abduction")
    assert k.before[i] == k.after[i] == math.pi  # the left arm stays overhead


def test_kick_rejects_unknown_coordinates_and_half_given_shapes():
    with pytest.raises(ValueError, match="no coordinate 'elbow'"):
        salto.kick(before={"elbow": 1}, after={})
    with pytest.raises(ValueError, match="found 2 angles; the body has 1"):
        salto.kick(before=[0, 1], after=[0, 1])
    with pytest.raises(ValueError, match="both before and after"):
        salto.kick(before=[0])


# ----------------------------------------------------------------------------------------------
# the phase split and the report


def test_report_is_the_command_lines():
    for name in ["default.yaml", "one_arm_1.5_somersaults_2_twists.yaml"]:
        path = os.path.join(EXAMPLES, name)
        assert salto.report(path) == run_cli("report", path).stdout
    path = os.path.join(EXAMPLES, "measured_arm.yaml")
    assert salto.report(path, samples=500, rtol=1e-11) == run_cli(
        "report", path, "--samples", "500", "--rtol", "1e-11").stdout


def test_phase_split_adds_up_to_the_simulated_somersault():
    dive = salto.load(DEFAULT)
    r = salto.simulate(dive, samples=2000, rtol=1e-12)
    p = salto.phase_split(dive, r)
    assert p.table == salto.report(dive).split("\n", 1)[1]
    assert p.l == pytest.approx(60)
    assert p.dynamic_phase + p.geometric_phase == pytest.approx(p.somersault_change, abs=1e-9)
    assert abs(p.residual) < 1e-9
    assert p.somersault_change == pytest.approx(2 * math.pi * r.final.somersaults, abs=1e-12)
    assert len(p.intervals) == len(r.intervals) == 3
    for a, b in zip(p.intervals, r.intervals):
        assert a.mean_energy == b.mean_energy and a.dynamic_phase == b.dynamic_phase
    assert p.five_stage and p.stages.twists == 3
    s = p.stages
    assert list(s.tau[[0, 4]]) == [0, 0]
    assert s.theorem_somersault == pytest.approx(p.somersault_change, abs=1e-9)
    assert s.master_somersault == pytest.approx(p.somersault_change, abs=1e-9)
    assert s.correction_solid_angle == pytest.approx(p.geometric_phase + s.twists * s.solid_angle, abs=1e-12)
    assert s.orbit.family == "around_smallest"


def test_phase_split_needs_samples():
    dive = salto.load(DEFAULT)
    with pytest.raises(ValueError, match="samples"):
        salto.phase_split(dive, salto.simulate(dive))
    with pytest.raises(ValueError, match="stencil"):
        salto.phase_split(dive, salto.simulate(dive, samples=100), stencil_points=1)


# ----------------------------------------------------------------------------------------------
# the designer


def designed_file(*args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "d.yaml")
        run_cli("design", *args, "--out", out, "-q")
        with open(out) as f:
            return f.read()


def without_comments(text):
    return "".join(line for line in text.splitlines(True) if not line.startswith("#"))


def test_design_writes_the_command_lines_dive():
    d = salto.design("one_arm_diver", somersaults=1.5, twists=2, flight_time=1.7)
    text = designed_file("--body", "one_arm_diver", "--somersaults", "1.5", "--twists", "2",
                         "--flight-time", "1.7")
    assert salto.expand(d.dive) == without_comments(text)
    assert f"# l = {d.l:.9f} kg m^2/s; tau1 = {d.timings.tau1:.9f}" in text
    t = d.timings
    assert t.flight_time == pytest.approx(1.7, abs=1e-12) and t.tau2 == 0.25 and t.tau4 == 0.25
    assert d.check.final.somersaults == pytest.approx(1.5, abs=1e-7)
    assert d.check.final.twists == pytest.approx(2, abs=1e-7)
    assert abs(d.somersault_error) < 1e-6 and abs(d.off_axis) < 1e-6
    assert list(d.dive.angular_momentum) == [0, d.l, 0]
    assert d.target.twists == 2 and not d.return_adjusted
    # the designed dive simulates as designed
    assert salto.simulate(d.dive).final.twists == d.check.final.twists


def test_design_with_moves_on_a_dives_body():
    preset = salto.design(twists=1, flight_time=1.6)
    for moves in [[("right_arm_abduction", 180, 0)], "right_arm_abduction:180:0"]:
        d = salto.design(DEFAULT, twists=1, flight_time=1.6, moves=moves, name="mine")
        assert d.l == preset.l and d.dive.name == "mine"
    text = designed_file("--body", DEFAULT, "--move", "right_arm_abduction:180:0",
                         "--somersaults", "1.5", "--twists", "1", "--flight-time", "1.6",
                         "--move-time", "0.3", "--profile", "quintic")
    d = salto.design(DEFAULT, twists=1, flight_time=1.6, moves=["right_arm_abduction:180:0"],
                     move_time=0.3, profile="quintic")
    assert salto.expand(d.dive) == without_comments(text)
    with pytest.raises(salto.DesignError, match="needs its twist-starting move") as info:
        salto.design(DEFAULT)
    assert info.value.kind == "bad_request"
    with pytest.raises(ValueError, match="COORD:FROM_DEG:TO_DEG"):
        salto.design(moves="right_arm_abduction:180")


@pytest.mark.parametrize("request_args", [
    ["--somersaults", "1.5", "--twists", "4", "--flight-time", "1.7"],   # unreachable
    ["--somersaults", "1.5", "--twists", "3", "--flight-time", "1.0"],   # flight too short
    ["--somersaults", "1.5", "--twists", "2", "--flight-time", "1.0", "--body", "human",
     "--return", "mirror"],                                                # asymmetric
])
def test_design_errors_carry_the_command_lines_message(request_args):
    args = dict(zip(request_args[::2], request_args[1::2]))
    with pytest.raises(salto.DesignError) as info:
        salto.design(args.get("--body", "one_arm_diver"), somersaults=float(args["--somersaults"]),
                     twists=int(args["--twists"]), flight_time=float(args["--flight-time"]),
                     return_timing=args.get("--return", "auto"))
    body = [] if "--body" in args else ["--body", "one_arm_diver"]
    with tempfile.TemporaryDirectory() as d:
        expected = cli_message("design", *body, *request_args, "--out", os.path.join(d, "x.yaml"))
    assert str(info.value) == expected
    assert str(info.value).startswith("no such dive: ")
    assert info.value.kind in ("unreachable", "flight_too_short", "asymmetric")
    assert isinstance(info.value, ValueError)


def test_design_by_code_and_with_actions_matches_the_command_line():
    # a piked code on the human: the piked technique, the split the command line takes for it
    d = salto.design("human", code="5154B", flight_time=1.85, split=0.5, name="5154B")
    text = designed_file("--body", "human", "--code", "5154B", "--flight-time", "1.85",
                         "--name", "5154B")
    assert salto.expand(d.dive) == without_comments(text)
    assert d.target.somersaults == 2.5 and d.target.twists == 2
    assert d.target.direction == "forward" and not d.target.plus_half_twist
    assert d.kick.somersault_inertia < 0.7 * d.kick.twisting_shape_inertia  # piked
    # a contact twist stopped by an arm: start/stop/contact_tilt as --stop and --contact-tilt
    args = dict(moves=["right_shoulder_abduction:0:0", "left_shoulder_abduction:180:180"],
                stop=[("right_shoulder_abduction", 180, 0, 0.25)], contact_tilt=6.245841)
    d = salto.design("human", somersaults=1.5, twists=2, flight_time=2.0, **args)
    text = designed_file("--body", "human", "--somersaults", "1.5", "--twists", "2",
                         "--flight-time", "2.0", "--move", "right_shoulder_abduction:0:0",
                         "--move", "left_shoulder_abduction:180:180", "--stop",
                         "right_shoulder_abduction:180:0:0.25", "--contact-tilt", "6.245841")
    assert salto.expand(d.dive) == without_comments(text)
    assert d.dive.angular_momentum[2] > 0
    # backward, and half a twist more, which the mirrored stop refuses with its miss
    back = salto.design(twists=1, flight_time=1.7, direction="backward")
    assert back.dive.angular_momentum[1] < 0 and back.target.direction == "backward"
    with pytest.raises(salto.DesignError, match=r"3 half twists \(1.5 twists\)") as info:
        salto.design(twists=1, flight_time=1.7, plus_half_twist=True)
    assert info.value.kind == "unreachable"
    with pytest.raises(ValueError, match="COORD:TO_DEG:AT_S:DURATION_S"):
        salto.design(start="left_hip_abduction:-20")
    with pytest.raises(ValueError, match="code: "):
        salto.design(code="5X36D")
    with pytest.raises(ValueError, match="direction"):
        salto.design(direction="sideways")


def test_design_by_a_fig_code_places_its_twist_as_the_command_line():
    # 802/ (full out): the twist in the 2nd somersault, the pure somersault first (split 1),
    # the same file as --code 802/; 820/ (full in) twists at take-off (split 0)
    out = salto.design("one_arm_diver", code="802/", flight_time=1.7, name="802/")
    text = designed_file("--body", "one_arm_diver", "--code", "802/", "--flight-time", "1.7",
                         "--name", "802/")
    assert salto.expand(out.dive) == without_comments(text)
    assert out.timings.tau5 == 0 and out.timings.tau1 > 0.5
    full_in = salto.design("one_arm_diver", code="820/", flight_time=1.7)
    assert full_in.timings.tau1 == 0 and full_in.timings.tau5 > 0.5
    # the same momentum: where the twist lies does not change the end state
    assert abs(out.l - full_in.l) < 1e-9 * out.l
    with pytest.raises(salto.DesignError, match="places the twist in the 2nd somersault") as info:
        salto.design("one_arm_diver", code="802/", flight_time=1.7, split=0.5)
    assert info.value.kind == "bad_request"
    # a technique outside a range of motion: refused with the numbers, unless asked
    arm = ["right_shoulder_abduction:180:-30", "left_shoulder_abduction:180:180"]
    with pytest.raises(salto.DesignError, match=r"-30 deg \(the twisting shape\) is outside the "
                       r"range of motion \[-20, 180\] deg") as info:
        salto.design("human", code="5132D", flight_time=1.7, moves=arm)
    assert info.value.kind == "bad_request"
    d = salto.design("human", code="5132D", flight_time=1.7, moves=arm, joint_ranges=False)
    assert abs(d.check.final.somersaults - 1.5) < 1e-6
    # the search among the human's techniques: 5136D with the second, as the command line
    d = salto.design("human", code="5136D", flight_time=1.7, name="5136D")
    text = designed_file("--body", "human", "--code", "5136D", "--flight-time", "1.7",
                         "--name", "5136D")
    assert salto.expand(d.dive) == without_comments(text)
    # a tucked code whose stop action cannot return L_B: refused with the nearest approach, as
    # the command line (not "did not converge")
    with pytest.raises(salto.DesignError, match=r"rad off the somersault axis") as info:
        salto.design("human", code="5134C", flight_time=1.45)
    assert info.value.kind == "unreachable"
    assert "the tucked technique's stop action does not bring L_B back" in str(info.value)


def test_design_rejects_bad_requests():
    with pytest.raises(salto.DesignError, match=r"somersaults must lie in \(0, 20\]") as info:
        salto.design(somersaults=0)
    assert info.value.kind == "bad_request"
    with pytest.raises(salto.DesignError, match="no coordinate 'wing'"):
        salto.design(moves=[("wing", 0, 90)])
    with pytest.raises(ValueError, match="profile"):
        salto.design(profile="jerky")
    with pytest.raises(ValueError, match="return_timing"):
        salto.design(return_timing="later")


# ----------------------------------------------------------------------------------------------
# the scan

SMALL_SCAN = dict(l_min=40, l_max=80, l_step=20, max_twists=2)
SMALL_SCAN_ARGS = ["--l-min", "40", "--l-max", "80", "--l-step", "20", "--max-twists", "2"]


def test_scan_csv_is_the_command_lines():
    s = salto.scan(progress=False, **SMALL_SCAN)
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "scan.csv")
        run_cli("scan", *SMALL_SCAN_ARGS, "--csv", out)
        with open(out) as f:
            assert salto.scan_csv(s) == f.read()
    assert list(s.rows.twists) == [0, 0, 0, 1, 1, 1, 2, 2, 2]
    assert list(s.rows.l) == [40, 60, 80] * 3
    assert s.rows.feasible.dtype == bool and s.rows.feasible.all()
    assert len(s.limits) == 3 and [lim.twists for lim in s.limits] == [0, 1, 2]
    assert s.max_feasible_twists == 2 and s.options.l_step == 20
    # the rows are designs: the flight time is the sum of the stages
    np.testing.assert_allclose(s.rows.flight_time,
                               s.rows.pure_somersault + s.rows.tau3 + s.rows.tau4 +
                               np.where(s.rows.twists > 0, 0.25, 0), rtol=1e-12)


def test_scan_does_not_depend_on_the_thread_count():
    one = salto.scan(threads=1, progress=False, **SMALL_SCAN)
    two = salto.scan(threads=2, progress=False, **SMALL_SCAN)
    assert salto.scan_csv(one) == salto.scan_csv(two)
    for a, b in zip(one.limits, two.limits):
        assert vars(a) == vars(b)


def test_scan_errors_carry_the_command_lines_message():
    with pytest.raises(salto.DesignError) as info:
        salto.scan(l_step=0, progress=False)
    assert str(info.value) == cli_message("scan", "--l-step", "0")
    assert info.value.kind == "bad_request"


# ----------------------------------------------------------------------------------------------
# batches


def example_dives():
    return [salto.load(os.path.join(EXAMPLES, f)) for f in EXAMPLE_FILES]


@pytest.mark.parametrize("threads", [1, 2])
def test_batch_equals_one_at_a_time_bit_for_bit(threads):
    dives = example_dives()
    batch = salto.simulate_many(dives, samples=30, threads=threads, progress=False)
    assert len(batch) == len(dives)
    for dive, b in zip(dives, batch):
        a = salto.simulate(dive, samples=30)
        assert b.dive == dive.name
        assert list(a.final.quaternion) == list(b.final.quaternion)
        assert list(a.final.angular_momentum_body) == list(b.final.angular_momentum_body)
        assert a.final.somersaults == b.final.somersaults and a.final.twists == b.final.twists
        for key in ["t", "L", "q", "somersault", "tilt", "twist"]:
            np.testing.assert_array_equal(getattr(a.samples, key), getattr(b.samples, key))
        assert [vars(i)["mean_energy"] for i in a.intervals] == [vars(i)["mean_energy"] for i in b.intervals]
        assert vars(a.diagnostics) == vars(b.diagnostics)


def test_batch_takes_paths_and_feeds_the_phase_split():
    r = salto.simulate_many([DEFAULT, DEFAULT], samples=2000, rtol=1e-12, progress=False)
    p = salto.phase_split(DEFAULT, r[1])
    assert p.table == salto.report(DEFAULT).split("\n", 1)[1]
    assert salto.simulate_many([], progress=False) == []


def test_batch_error_names_the_dive():
    rigid = salto.parse("""
name: rigid
body: {segments: [{name: box, mass: 70, inertia: [11.0, 10.5, 1.1]}]}
takeoff: {angular_momentum: [0, 60, 0]}
duration: 1.3
""")
    dive = salto.load(DEFAULT)
    steps = salto.simulate(rigid).diagnostics
    limit = steps.steps + steps.rejected_steps + 1
    with pytest.raises(salto.SimulationError) as alone:
        salto.simulate(dive, max_steps=limit)
    with pytest.raises(salto.BatchError) as info:
        salto.simulate_many([rigid, dive, rigid, dive], max_steps=limit, threads=2, progress=False)
    assert info.value.index == 1
    assert str(info.value) == "dive 1: " + str(alone.value)
    assert isinstance(info.value, salto.SimulationError)
    with pytest.raises(ValueError, match="rtol"):
        salto.simulate_many([dive], rtol=0)


def test_batches_release_the_gil():
    dives = [salto.load(DEFAULT)] * 40  # about 0.4 s
    done = threading.Event()
    worker = threading.Thread(target=lambda: (salto.simulate_many(
        dives, samples=1000, rtol=1e-14, threads=1, progress=False), done.set()))
    spins = 0
    worker.start()
    while not done.is_set() and worker.is_alive():
        spins += 1
    worker.join()
    assert done.is_set() and spins > 1000


# ----------------------------------------------------------------------------------------------
# progress reports and Ctrl-C


def test_progress_callable_gets_increasing_counts_ending_with_the_total():
    calls = []
    s = salto.scan(progress=lambda done, total: calls.append((done, total)), **SMALL_SCAN)
    total = len(s.rows.l) + len(s.limits)
    assert calls and calls[-1] == (total, total)
    assert all(t == total for _, t in calls)
    assert all(a[0] < b[0] for a, b in zip(calls, calls[1:]))
    calls.clear()
    salto.simulate_many([DEFAULT] * 5, progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (5, 5) and all(a[0] < b[0] for a, b in zip(calls, calls[1:]))


def test_automatic_progress_writes_nothing_when_stderr_is_no_terminal(capsys):
    assert not sys.stderr.isatty()  # pytest's capture
    salto.scan(**SMALL_SCAN)
    salto.simulate_many([DEFAULT] * 3)
    assert capsys.readouterr().err == ""
    # forced, the bar is the command line's and is cleared at the end
    salto.simulate_many([DEFAULT] * 3, progress=True)
    err = capsys.readouterr().err
    assert err.startswith("\rsimulate [") and "] 3/3" in err and err.endswith("\r\033[K")


def test_a_failing_progress_callback_stops_the_run():
    def fail(done, total):
        raise RuntimeError(f"stop at {done}")

    with pytest.raises(RuntimeError, match="stop at 1"):
        salto.simulate_many([DEFAULT] * 4, threads=1, progress=fail)
    with pytest.raises(RuntimeError, match="stop at"):
        salto.simulate_many([DEFAULT] * 50, samples=1000, threads=2, progress=fail)
    with pytest.raises(TypeError):
        salto.scan(progress="yes")


MAIN_THREAD = pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                                 reason="signals reach the main thread only")


@MAIN_THREAD
def test_ctrl_c_stops_a_batch():
    # about 10 ms per dive: 4000 of them take far longer than the 0.3 s before the signal
    dives = [salto.load(DEFAULT)] * 4000
    start = time.monotonic()
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            salto.simulate_many(dives, samples=1000, rtol=1e-14, threads=2, progress=False)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 5


@MAIN_THREAD
def test_ctrl_c_during_a_progress_report_stops_the_scan():
    calls = []

    def interrupt(done, total):
        calls.append(done)
        if len(calls) == 1:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        salto.scan(l_min=40, l_max=160, l_step=1, max_twists=3, threads=1, progress=interrupt)
    assert len(calls) <= 2  # the run stopped at the next report


# ----------------------------------------------------------------------------------------------
# dives as dicts


@pytest.mark.parametrize("name", EXAMPLE_FILES)
def test_dicts_round_trip(name):
    dive = salto.load(os.path.join(EXAMPLES, name))
    d = dive.to_dict()
    assert set(d) >= {"name", "body", "takeoff", "duration"}
    assert isinstance(d["duration"], float) and d["name"] == dive.name
    again = salto.dive_from_dict(json.loads(json.dumps(d)))
    assert salto.expand(again) == salto.expand(dive)
    assert again.to_dict() == d
    # the same dive as the canonical file's, bit for bit (which equals the original up to the
    # last bit of re-normalised axes: salto expand)
    expanded = salto.parse(salto.expand(dive))
    a, b = salto.simulate(again).final, salto.simulate(expanded).final
    assert list(a.quaternion) == list(b.quaternion) and a.twists == b.twists
    np.testing.assert_allclose(a.quaternion, salto.simulate(dive).final.quaternion, atol=1e-9)


def test_shifting_a_move_by_ten_milliseconds():
    # the example of docs/python.md
    dive = salto.load(DEFAULT)
    d = dive.to_dict()
    d["motion"]["right_arm_abduction"]["moves"][0]["at"] += 0.010  # the arm comes down 10 ms late
    late = salto.dive_from_dict(d)
    assert late.duration == dive.duration
    base, shifted = salto.simulate(dive), salto.simulate(late)
    assert abs(shifted.final.twists - base.final.twists) > 1e-3
    assert abs(shifted.final.tilt_deg) > 0.1  # the momentum no longer returns onto the axis
    # numpy values are accepted
    d["takeoff"]["angular_momentum"] = np.array([0.0, 61.0, 0.0])
    assert list(salto.dive_from_dict(d).angular_momentum) == [0, 61, 0]


def test_dicts_are_validated_with_the_dive_files_messages():
    d = salto.load(DEFAULT).to_dict()
    d["body"]["segments"][1]["mass"] = -3
    with pytest.raises(salto.DiveFileError) as info:
        salto.dive_from_dict(d, name="mine.json")
    assert info.value.key == "body.segments[1].mass" and "positive" in info.value.problem
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "mine.json")
        with open(path, "w") as f:
            f.write(json.dumps(d, indent=1))
        with pytest.raises(salto.DiveFileError) as from_file:
            salto.dive_from_dict(d, name=path)
        assert str(from_file.value) == cli_message("simulate", path)
    with pytest.raises(TypeError):
        salto.dive_from_dict({"name": object()})


def test_shape_at_a_time():
    dive = salto.load(DEFAULT)
    assert dive.shape(0.0) == {"right_arm_abduction": math.pi}
    assert dive.shape(0.25)["right_arm_abduction"] == pytest.approx(0, abs=1e-15)


def _as_json(value):
    """A result's field as the JSON results write it: arrays as lists, classes as dicts."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if hasattr(value, "__dataclass_fields__"):  # an optional field the JSON leaves out is None
        return {k: _as_json(getattr(value, k)) for k in value.__dataclass_fields__
                if getattr(value, k) is not None}
    if isinstance(value, (list, tuple)):
        return [_as_json(v) for v in value]
    return value


@pytest.mark.parametrize("name", ["human_pike_two_and_half.yaml", "measured_arm.yaml"])
def test_the_result_is_the_json_results_field_for_field(name, tmp_path):
    # one description of a result: salto.simulate's classes hold exactly what
    # `salto simulate --json` writes (docs/results.md), every double the same
    path = os.path.join(EXAMPLES, name)
    out = tmp_path / "r.json"
    run_cli("simulate", path, "--samples", "40", "--json", str(out), "-q")
    expected = json.loads(out.read_text())
    got = _as_json(salto.simulate(salto.load(path), samples=40))
    for key in ("dive", "final", "max_tilt_deg", "intervals", "diagnostics", "samples"):
        assert got[key] == expected[key], key
    # with the error estimate too: its numbers, and the same results as without
    run_cli("simulate", path, "--samples", "40", "--error-estimate", "--json", str(out), "-q")
    estimated = json.loads(out.read_text())
    got = _as_json(salto.simulate(salto.load(path), samples=40, estimate_error=True))
    assert got["diagnostics"] == estimated["diagnostics"]
    assert estimated["diagnostics"]["error_estimate"]["solves"] == 2
    for key in ("final", "intervals", "samples"):
        assert estimated[key] == expected[key], key
