"""Every rejected dive file of tests/bad/ (a glob, so new files are covered): salto.load raises
DiveFileError whose text is exactly what `salto simulate FILE` prints after "salto: ", and the
command exits with status 2."""

import glob
import os
import subprocess

import pytest

import salto

SOURCE = os.environ.get("SALTO_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("SALTO_CLI", "salto")
BAD = os.path.join(SOURCE, "tests", "bad")
FILES = sorted(glob.glob(os.path.join(BAD, "*.yaml")))

# Cases of the corpus that are about the command line rather than about a file go here, each
# with its reason (none at present: every tests/bad/*.yaml is a file `salto simulate` rejects).
COMMAND_LINE_CASES = {}


def test_the_corpus_is_there():
    assert len(FILES) >= 100


@pytest.mark.parametrize("path", FILES, ids=[os.path.basename(f) for f in FILES])
def test_load_raises_the_command_line_message(path):
    name = os.path.basename(path)
    if name in COMMAND_LINE_CASES:
        pytest.skip(COMMAND_LINE_CASES[name])
    cli = subprocess.run([CLI, "simulate", path], capture_output=True, text=True, timeout=60)
    assert cli.returncode == 2, cli.stderr
    assert cli.stdout == ""
    assert cli.stderr.startswith("salto: ") and cli.stderr.endswith("\n") and cli.stderr.count("\n") == 1
    with pytest.raises(salto.DiveFileError) as info:
        salto.load(path)
    e = info.value
    assert str(e) == cli.stderr[len("salto: "):-1]
    assert isinstance(e, ValueError)
    # the parts of the message, as attributes
    assert str(e) == f"{e.file}:{e.line}: {e.key}: {e.problem}"
