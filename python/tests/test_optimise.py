"""salto.optimise: the same optimum as `salto optimise`, a dive that lands, and the history."""

import json
import math
import os
import subprocess
import tempfile

import numpy as np
import pytest

import salto

SALTO = os.environ.get("SALTO_CLI", "salto")
# the designer's landing contract, 1e-6 rad, in turns
LANDING_TURNS = 1e-6 / (2 * math.pi)


def test_least_effort_lands_and_matches_the_command_line():
    r = salto.optimise("one_arm_diver", somersaults=1.5, twists=2, flight_time=1.7,
                       minimise="effort", free=["right_arm_abduction"], threads=1)
    assert r.objective == "effort" and r.twists == 2
    assert [p.name for p in r.parameters] == ["right_arm_abduction.to", "move_time"]
    assert r.evaluations == len(r.history.objective) == r.history.x.shape[0]
    feasible = r.history.objective[r.history.feasible]
    assert r.value == pytest.approx(np.min(feasible), rel=0, abs=0)
    final = salto.simulate(r.dive).final
    assert final.somersaults == pytest.approx(1.5, abs=LANDING_TURNS)
    assert abs(final.twists) == pytest.approx(2, abs=LANDING_TURNS)
    if not os.path.exists(SALTO):
        pytest.skip("the salto command is not at SALTO_CLI")
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run(
            [SALTO, "optimise", "--body", "one_arm_diver", "--somersaults", "1.5", "--twists",
             "2", "--flight-time", "1.7", "--minimise", "effort", "--free",
             "right_arm_abduction", "--json", "--out", os.path.join(tmp, "d.yaml")],
            check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    assert j["objective"] == r.value  # the same computation, every thread count
    assert j["evaluations"] == r.evaluations


def test_bad_requests_raise():
    with pytest.raises(ValueError, match="give one of"):
        salto.optimise("one_arm_diver", free=["right_arm_abduction"])
    with pytest.raises(ValueError, match="give twists"):
        salto.optimise("one_arm_diver", minimise="tilt", free=["right_arm_abduction"])
    with pytest.raises(salto.DesignError, match="no such coordinate"):
        salto.optimise("one_arm_diver", twists=2, minimise="tilt", free=["left_knee"])


def test_moves_of_their_own_timing_match_the_command_line():
    kwargs = dict(somersaults=1.5, twists=2, flight_time=1.85, minimise="effort",
                  free=["right_shoulder_abduction", "left_shoulder_abduction"],
                  move_timing="each", global_points=8, local_starts=1, local_evaluations=15)
    r = salto.optimise("human", threads=1, **kwargs)
    names = [p.name for p in r.parameters]
    assert names[-3:] == ["right_shoulder_abduction.duration",
                          "left_shoulder_abduction.duration", "left_shoulder_abduction.at"]
    assert all(0.2 <= p.value <= 0.5 for p in r.parameters if p.name.endswith(".duration"))
    final = salto.simulate(r.dive).final
    assert abs(final.twists) == pytest.approx(2, abs=LANDING_TURNS)
    with pytest.raises(ValueError, match="move_timing"):
        salto.optimise("human", move_timing="own", **{k: v for k, v in kwargs.items()
                                                       if k != "move_timing"})
    if not os.path.exists(SALTO):
        pytest.skip("the salto command is not at SALTO_CLI")
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run(
            [SALTO, "optimise", "--body", "human", "--somersaults", "1.5", "--twists", "2",
             "--flight-time", "1.85", "--minimise", "effort", "--free",
             "right_shoulder_abduction", "left_shoulder_abduction", "--move-timing", "each",
             "--global-points", "8", "--local-starts", "1", "--local-evaluations", "15",
             "--json", "--out", os.path.join(tmp, "d.yaml")],
            check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    assert j["objective"] == r.value  # the same computation on another thread count
    assert [p["name"] for p in j["parameters"]] == names
