"""salto.body, salto.load_body and salto.export_biomod: the same numbers as `salto body --json`
(bit for bit: one computation), on dive files, Yeadon measurement files and .bioMod models."""

import json
import os
import subprocess
import tempfile
import warnings

import pytest

import salto

SOURCE = os.environ.get("SALTO_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("SALTO_CLI", "salto")
EXAMPLES = os.path.join(SOURCE, "examples")
BODIES = os.path.join(EXAMPLES, "bodies")
SHARED = os.path.join(SOURCE, "..", "shared", "data")

# an exported .bioMod read back: the same body up to the rounding of re-expressed frames
ROUND_TRIP = 1e-12


def cli_body(path, *args):
    out = subprocess.run([CLI, "body", path, "--json", *args], check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out)


@pytest.mark.parametrize("path", [
    os.path.join(EXAMPLES, "default.yaml"),
    os.path.join(BODIES, "yeadon_male1.txt"),
    os.path.join(BODIES, "athlete_01.bioMod"),
])
def test_body_matches_the_command_line_exactly(path):
    b = salto.body(path)
    doc = cli_body(path)
    assert b.mass == doc["mass"]
    assert b.com == doc["com"]
    assert b.inertia == doc["inertia"]
    assert b.principal_moments == doc["principal_moments"]
    assert b.principal_axes == doc["principal_axes"]
    assert [s.name for s in b.segments] == [s["name"] for s in doc["segments"]]
    assert b.segments[0].parent is None


def test_body_at_a_time_of_the_dive():
    path = os.path.join(EXAMPLES, "default.yaml")
    assert salto.body(path, at=0.3).principal_moments == cli_body(path, "--at", "0.3")[
        "principal_moments"]
    with pytest.raises(ValueError, match="at"):
        salto.body(path, at=100)


def test_what_loading_noticed_is_a_warning():
    female = os.path.join(SHARED, "yeadon", "female1.txt")
    if not os.path.exists(female):
        pytest.skip("the shared Yeadon samples are not beside the project")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        salto.load_body(female)
    assert caught and all(issubclass(w.category, UserWarning) for w in caught)


def test_export_reads_back_to_the_same_body():
    # body files on their own: the model is the body in its zero shape, as they are
    for path in (os.path.join(BODIES, "athlete_01.bioMod"), os.path.join(BODIES, "yeadon_male1.txt")):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "body.bioMod")
            salto.export_biomod(path, out)
            a, b = salto.body(out), salto.body(path)
            assert abs(a.mass - b.mass) <= ROUND_TRIP * b.mass
            for x, y in zip(a.principal_moments, b.principal_moments):
                assert abs(x - y) <= ROUND_TRIP * y


def test_a_bad_model_is_a_dive_file_error_naming_it():
    with tempfile.TemporaryDirectory() as d:
        bad = os.path.join(d, "bad.bioMod")
        with open(bad, "w") as f:
            f.write("version 4\nsegment Trunk\n  mass -3\nendsegment\n")
        with pytest.raises(salto.DiveFileError, match="bad.bioMod:3"):
            salto.body(bad)
