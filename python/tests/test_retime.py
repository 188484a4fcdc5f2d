"""Dive.with_move_times and simulate_many(final_only=True): the fast path of large batches
(examples/dask). Checked against the slow path through dicts and full results."""
import os
import re

import numpy as np
import pytest

import salto

HERE = os.path.dirname(os.path.abspath(__file__))
DIVE = os.path.join(HERE, "..", "..", "examples", "designed_1.5_somersaults_2_twists.yaml")
ARM = "right_arm_abduction"


@pytest.fixture(scope="module")
def design():
    return salto.load(DIVE)


def test_unchanged_times_give_the_same_bits(design):
    moves = design.to_dict()["motion"][ARM]["moves"]
    same = design.with_move_times({ARM: [(m["at"], m["duration"]) for m in moves]})
    a, b = salto.simulate(design).final, salto.simulate(same).final
    assert np.array_equal(a.quaternion, b.quaternion) and a.twists == b.twists


def test_retimed_dive_equals_the_dict_round_trip(design):
    d = design.to_dict()
    d["motion"][ARM]["moves"][0]["at"] = 0.01
    d["motion"][ARM]["moves"][1]["duration"] = 0.27
    slow = salto.dive_from_dict(d)
    fast = design.with_move_times({ARM: [(0.01, 0.25), (d["motion"][ARM]["moves"][1]["at"], 0.27)]})
    a, b = salto.simulate(slow).final, salto.simulate(fast).final
    assert np.array_equal(a.quaternion, b.quaternion)
    assert a.somersaults == b.somersaults and a.twists == b.twists
    assert abs(a.twists - 2) > 1e-3  # the change matters


@pytest.mark.parametrize("times, message", [
    ({ARM: [(0.0, 0.25)]}, "has 2 moves; found 1"),
    ({ARM: [(0.0, 0.25), (0.2, 0.25)]}, "must not overlap"),
    ({ARM: [(0.0, 0.25), (1.6, 0.25)]}, "lies outside the flight"),
    ({ARM: [(-0.01, 0.25), (1.0, 0.25)]}, "lies outside the flight"),
    ({"left_knee": [(0.0, 0.25)]}, "is not a coordinate with moves"),
])
def test_bad_times_are_value_errors(design, times, message):
    with pytest.raises(ValueError, match=message):
        design.with_move_times(times)


def test_final_only_matches_full_results(design):
    dives = [design.with_move_times({ARM: [(0.002 * k, 0.25), (1.09, 0.25 + 0.001 * k)]})
             for k in range(6)]
    full = salto.simulate_many(dives, threads=2, progress=False)
    final = salto.simulate_many(dives, threads=2, progress=False, final_only=True)
    assert final.quaternion.shape == (6, 4) and final.angular_momentum_body.shape == (6, 3)
    for k, r in enumerate(full):
        assert np.array_equal(final.quaternion[k], r.final.quaternion)
        assert np.array_equal(final.angular_momentum_body[k], r.final.angular_momentum_body)
        for field in ("time", "somersaults", "twists", "tilt_deg", "dynamic_phase"):
            assert getattr(final, field)[k] == getattr(r.final, field), field
    with pytest.raises(ValueError, match="final_only takes no samples"):
        salto.simulate_many(dives, samples=3, final_only=True)


def test_every_integrator_by_name(design):
    for name in ("rkf78", "cash_karp54", "dopri5", "bulirsch_stoer"):
        r = salto.simulate(design, integrator=name, rtol=1e-10)
        assert abs(r.final.twists - 2) < 1e-6, name
    with pytest.raises(ValueError, match="integrator must be one of"):
        salto.simulate(design, integrator="euler")


@pytest.mark.parametrize("inertia, momentum, message", [
    ([1, 2, 3], [1e200, 1e200, 0], "momentum: found 1e+200; components must be at most 1e9"),
    ([1, 2, 3], [1e-300, 0, 0], "momentum: |L| = 1e-300 kg m^2/s; it must be 0 or at least 1e-9"),
    ([1e12, 1e12, 1e12], [0, 1, 0], "inertia: found 1000000000000; principal moments must be"),
    ([1, 1, 3], [0, 1, 0], "break the triangle inequality"),
])
def test_top_rejects_what_the_command_line_rejects(inertia, momentum, message):
    # salto.top shares theory::CheckTopInput with `salto top` (no silent inf or 0 energy)
    with pytest.raises(ValueError, match=re.escape(message)):
        salto.top(inertia, momentum)
