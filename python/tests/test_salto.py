"""Tests of the salto Python module: the same reference cases as the C++ and CLI tests, and the
same numbers (bit for bit where both come from the same computation)."""

import json
import math
import os
import subprocess
import tempfile
import threading

import numpy as np
import pytest

import salto

SOURCE = os.environ.get("SALTO_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("SALTO_CLI", "salto")
EXAMPLES = os.path.join(SOURCE, "examples")
BAD = os.path.join(SOURCE, "tests", "bad")


def cli_json(path, *args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "r.json")
        subprocess.run([CLI, "simulate", "-q", path, "--json", out, *args], check=True)
        with open(out) as f:
            return json.load(f)


@pytest.mark.parametrize("name", sorted(f for f in os.listdir(EXAMPLES) if f.endswith(".yaml")))
def test_every_example_matches_the_command_line_exactly(name):
    path = os.path.join(EXAMPLES, name)
    r = salto.simulate(salto.load(path), samples=25)
    doc = cli_json(path, "--samples", "25")
    assert list(r.final.quaternion) == doc["final"]["quaternion"]
    assert list(r.final.angular_momentum_body) == doc["final"]["angular_momentum_body"]
    assert r.final.twists == doc["final"]["twists"]
    assert r.final.somersaults == doc["final"]["somersaults"]
    assert r.samples.L.shape == (25, 3) and r.samples.q.shape == (25, 4)
    assert r.samples.L.tolist() == doc["samples"]["L"]
    assert r.samples.twist.tolist() == doc["samples"]["twist"]
    assert [iv.mean_energy for iv in r.intervals] == [iv["mean_energy"] for iv in doc["intervals"]]
    assert r.diagnostics.rhs_evaluations == doc["diagnostics"]["rhs_evaluations"]


def test_integrate_rigid_matches_the_command_line_and_the_closed_form():
    path = os.path.join(EXAMPLES, "one_arm_1.5_somersaults_2_twists.yaml")
    integrated = salto.simulate(path, rtol=1e-13, integrate_rigid=True)
    doc = cli_json(path, "--rtol", "1e-13", "--integrate-rigid")
    assert list(integrated.final.quaternion) == doc["final"]["quaternion"]
    assert integrated.diagnostics.closed_form_intervals == 0
    assert doc["diagnostics"]["closed_form_intervals"] == 0
    assert doc["options"]["closed_form_rigid"] is False
    exact = salto.simulate(path, rtol=1e-13)
    assert exact.diagnostics.closed_form_intervals >= 1  # the twisting stage; the last may be near
    # the separatrix of the middle axis, where the closed form declines
    assert exact.diagnostics.rhs_evaluations < integrated.diagnostics.rhs_evaluations
    assert abs(exact.final.twists - integrated.final.twists) < 1e-10
    many = salto.simulate_many([path], rtol=1e-13, integrate_rigid=True, final_only=True)
    assert list(many.quaternion[0]) == list(integrated.final.quaternion)


def test_default_dive_is_three_twists_and_keeps_its_momentum():
    r = salto.simulate(os.path.join(EXAMPLES, "default.yaml"), samples=101)
    assert abs(r.final.twists - 3.0) < 1e-6
    # |L_B| is constant along the flight (projection keeps it to rounding)
    norms = np.linalg.norm(r.samples.L, axis=1)
    assert np.max(np.abs(norms / 60.0 - 1)) < 1e-13
    # unit quaternions
    assert np.max(np.abs(np.linalg.norm(r.samples.q, axis=1) - 1)) < 1e-14
    assert r.samples.t[0] == 0 and r.samples.t[-1] == r.final.time


def test_bad_files_raise_the_command_line_message():
    # every file of tests/bad/: test_bad_files.py
    path = os.path.join(BAD, "mass_negative.yaml")
    with pytest.raises(salto.DiveFileError) as info:
        salto.load(path)
    cli = subprocess.run([CLI, "simulate", path], capture_output=True, text=True)
    assert cli.returncode == 2
    assert cli.stderr == "salto: " + str(info.value) + "\n"
    assert isinstance(info.value, ValueError)
    assert info.value.key == "body.segments[1].mass" and info.value.file == path


def test_parse_builds_a_dive_in_code():
    text = """
name: rigid
body:
  segments:
    - {name: box, mass: 70, inertia: [11.0, 10.5, 1.1]}
takeoff: {angular_momentum: [0, 60, 0]}
duration: 1.3
"""
    dive = salto.parse(text)
    assert dive.segments == ["box"] and dive.coordinates == []
    r = salto.simulate(dive)
    # a steady somersault about the middle axis: rotation l T / J_y
    assert math.isclose(r.final.somersaults * 2 * math.pi, 60 / 10.5 * 1.3, rel_tol=1e-9)
    assert "box" in salto.expand(dive)


def test_top_agrees_with_the_command_line():
    t = salto.top([14.3, 13.7, 0.9], [0, 60, 5])
    cli = json.loads(subprocess.run([CLI, "top", "--inertia", "14.3,13.7,0.9", "--momentum", "0,60,5", "--json"],
                                    capture_output=True, text=True, check=True).stdout)
    for key in ["energy", "period", "solid_angle", "rotation", "rotation_number", "family", "axis", "steady",
                "momentum"]:
        assert getattr(t, key) == cli[key]
    assert math.isclose(t.rotation, 2 * t.energy * t.period / math.sqrt(3625) - t.solid_angle, rel_tol=1e-12)


def test_bad_options_raise_value_errors():
    dive = salto.load(os.path.join(EXAMPLES, "default.yaml"))
    with pytest.raises(ValueError, match="rtol"):
        salto.simulate(dive, rtol=0)
    with pytest.raises(ValueError, match="integrator"):
        salto.simulate(dive, integrator="euler")


def test_simulations_run_in_parallel_threads():
    dive = salto.load(os.path.join(EXAMPLES, "default.yaml"))
    expected = salto.simulate(dive).final.quaternion
    results = [None] * 4

    def work(i):
        results[i] = salto.simulate(dive).final.quaternion

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for q in results:
        assert list(q) == list(expected)
