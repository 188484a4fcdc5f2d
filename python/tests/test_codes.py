"""salto.scan and salto.optimise by a dive code: what `salto scan --code` and `salto optimise
--code` compute and refuse, with the same bytes and messages."""

import json
import math
import os
import subprocess
import tempfile

import numpy as np
import pytest

import salto

CLI = os.environ.get("SALTO_CLI", "salto")
# the designer's landing contract, 1e-6 rad, in turns
LANDING_TURNS = 1e-6 / (2 * math.pi)
GRID = dict(l_min=60, l_max=80, l_step=10, max_twists=1)
GRID_ARGS = ["--l-min", "60", "--l-max", "80", "--l-step", "10", "--max-twists", "1"]
# a tiny optimiser budget: the test checks the wiring of the code, not the optimum
BUDGET = dict(global_points=3, local_starts=1, local_evaluations=4, threads=1)
BUDGET_ARGS = ["--global-points", "3", "--local-starts", "1", "--local-evaluations", "4",
               "--threads", "1"]


def need_cli():
    if not os.path.exists(CLI):
        pytest.skip("the salto command is not at SALTO_CLI")


def cli_csv(*args):
    need_cli()
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "scan.csv")
        subprocess.run([CLI, "scan", *args, "--csv", out], check=True, capture_output=True,
                       timeout=60)
        with open(out) as f:
            return f.read()


def cli_message(*args):
    """What the command line prints after "salto: " for a rejected request (exit status 2)."""
    need_cli()
    r = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith("salto: ") and r.stderr.count("\n") == 1
    return r.stderr[len("salto: "):-1]


# ----------------------------------------------------------------------------------------------
# scan


def test_scan_by_a_piked_code_is_the_command_lines_and_turns_piked():
    s = salto.scan("human", code="5132B", progress=False, **GRID)
    assert salto.scan_csv(s) == cli_csv("--body", "human", "--code", "5132B", *GRID_ARGS)
    assert s.options.somersaults == 1.5 and s.options.direction == "forward"
    assert not s.options.half_twists
    assert list(s.rows.half_twists) == [0, 0, 0, 2, 2, 2]
    assert list(s.rows.twists) == [0, 0, 0, 1, 1, 1]
    # independent of the CLI: the piked shape turns faster than the layout, so at the same l
    # the pure somersault (n = 0, T = 2 pi m I_yy / l) is shorter than the straight code's
    straight = salto.scan("human", code="5132D", progress=False, **GRID)
    assert np.all(s.rows.flight_time[:3] < 0.8 * straight.rows.flight_time[:3])


def test_scan_by_an_odd_half_twist_code_has_rows_every_half_twist():
    s = salto.scan("human", code="5131D", progress=False, **GRID)
    assert salto.scan_csv(s) == cli_csv("--body", "human", "--code", "5131D", *GRID_ARGS)
    assert s.options.half_twists
    assert list(s.rows.half_twists) == [0] * 3 + [1] * 3 + [2] * 3
    assert list(s.rows.twists) == [0] * 3 + [0] * 3 + [1] * 3
    # the mirrored stop cannot end half a twist on the axis (docs/design.md, "Dive codes")
    assert not s.rows.feasible[3:6].any() and s.rows.feasible[6:].all()
    assert [lim.half_twists for lim in s.limits] == [0, 1, 2]
    assert "cannot end on the somersault axis" in s.limits[1].reason
    assert s.max_feasible_half_twists == 2 and s.max_feasible_twists == 1


def test_scan_half_twists_without_a_code_is_the_command_lines():
    s = salto.scan(half_twists=True, progress=False, l_min=60, l_max=70, l_step=10,
                   max_twists=1)
    assert salto.scan_csv(s) == cli_csv("--half-twists", "--l-min", "60", "--l-max", "70",
                                        "--l-step", "10", "--max-twists", "1")
    assert list(s.rows.half_twists) == [0, 0, 1, 1, 2, 2]


def test_scan_by_a_fig_code_takes_its_direction():
    back = salto.scan("human", code="42/", direction="back", progress=False, **GRID)
    assert back.options.direction == "backward" and back.options.somersaults == 1.0
    assert salto.scan_csv(back) == cli_csv("--body", "human", "--code", "42/", "--direction",
                                           "back", *GRID_ARGS)


def test_scan_by_code_refusals():
    with pytest.raises(ValueError, match="max_twists 1: 5134D has 2 twists; give at least 2"):
        salto.scan("human", code="5134D", progress=False, **GRID)
    with pytest.raises(ValueError, match="leave out somersaults"):
        salto.scan(code="5132D", somersaults=2.5, progress=False)
    with pytest.raises(ValueError, match="direction goes with a FIG code"):
        salto.scan(direction="back", progress=False)
    with pytest.raises(ValueError, match="World Aquatics dive number, which names its direction"):
        salto.scan(code="5132D", direction="back", progress=False)
    with pytest.raises(ValueError, match="^code: ") as info:
        salto.scan(code="5032D", progress=False)
    assert str(info.value) == "code: " + cli_message("scan", "--code", "5032D")
    # the one-armed diver does not pike: the code's position is out of its reach
    with pytest.raises(salto.DesignError) as info:
        salto.scan(code="5132B", progress=False, **GRID)
    assert info.value.kind == "unreachable"
    assert str(info.value) == cli_message("scan", "--code", "5132B", *GRID_ARGS)


# ----------------------------------------------------------------------------------------------
# optimise


def test_optimise_by_a_whole_twist_code_is_the_command_lines():
    r = salto.optimise("one_arm_diver", code="5132D", flight_time=1.7, minimise="effort",
                       free=["right_arm_abduction"], **BUDGET)
    assert r.somersaults == 1.5 and r.twists == 1
    final = salto.simulate(r.dive).final
    assert final.somersaults == pytest.approx(1.5, abs=LANDING_TURNS)
    assert abs(final.twists) == pytest.approx(1, abs=LANDING_TURNS)
    need_cli()
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run(
            [CLI, "optimise", "--body", "one_arm_diver", "--code", "5132D", "--flight-time",
             "1.7", "--minimise", "effort", "--free", "right_arm_abduction", *BUDGET_ARGS,
             "--json", "--out", os.path.join(tmp, "d.yaml")],
            check=True, capture_output=True, text=True, timeout=60).stdout
    j = json.loads(out)
    assert j["objective"] == r.value and j["evaluations"] == r.evaluations


def test_optimise_by_a_back_code_somersaults_backward():
    r = salto.optimise("one_arm_diver", code="42/", direction="back", flight_time=1.5,
                       minimise="effort", free=["right_arm_abduction"], **BUDGET)
    assert r.somersaults == 1.0 and r.twists == 1
    # L_B(0) = (0, -l, 0): the dive somersaults the other way round, as salto.design's
    assert r.dive.angular_momentum[1] < 0
    back = salto.design(somersaults=1, twists=1, flight_time=1.5, direction="backward")
    assert back.dive.angular_momentum[1] < 0
    assert salto.simulate(r.dive).final.somersaults == pytest.approx(1.0, abs=LANDING_TURNS)


def test_optimise_by_an_odd_half_twist_code_is_refused_as_the_command_line():
    args = ["optimise", "--body", "one_arm_diver", "--code", "5133D", "--flight-time", "1.7",
            "--minimise", "effort", "--free", "right_arm_abduction", "--out", "unused.yaml"]
    with pytest.raises(salto.DesignError) as info:
        salto.optimise(code="5133D", flight_time=1.7, minimise="effort",
                       free=["right_arm_abduction"], **BUDGET)
    assert str(info.value).startswith("5133D: no such dive: ")
    assert "odd half twists are not designable" in str(info.value)
    assert info.value.kind == "unreachable"
    assert str(info.value) == cli_message(*args)


def test_optimise_by_code_refusals():
    free = ["right_arm_abduction"]
    with pytest.raises(ValueError) as info:
        salto.optimise(code="5132B", minimise="effort", free=free)
    assert str(info.value) == cli_message(
        "optimise", "--body", "one_arm_diver", "--code", "5132B", "--flight-time", "1.7", "--minimise", "effort", "--free", *free, "--out", "x")
    with pytest.raises(ValueError) as info:
        salto.optimise(code="40/", minimise="effort", free=free)
    assert str(info.value) == cli_message(
        "optimise", "--body", "one_arm_diver", "--code", "40/", "--flight-time", "1.7", "--minimise", "effort", "--free", *free, "--out", "x")
    with pytest.raises(ValueError, match="leave out somersaults, twists and backward"):
        salto.optimise(code="5132D", twists=1, minimise="effort", free=free)
    with pytest.raises(ValueError, match="leave out somersaults, twists and backward"):
        salto.optimise(code="5132D", backward=True, minimise="effort", free=free)
    with pytest.raises(ValueError, match="direction goes with a FIG code"):
        salto.optimise(twists=1, direction="back", minimise="effort", free=free)
    with pytest.raises(ValueError, match="expected forward or back"):
        salto.optimise(code="42/", direction="backwards", minimise="effort", free=free)
