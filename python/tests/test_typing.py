"""The type stub (salto/__init__.pyi) against the module it describes: the same public names,
the same parameters and defaults, result classes with the stub's fields holding values of the
stub's types, defaults that come from the C++ options, and mypy --strict on typed code."""

import ast
import dataclasses
import inspect
import os
import re
import subprocess
import sys
import types

import numpy as np
import pytest

import salto

SOURCE = os.environ.get("SALTO_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(SOURCE, "examples")
DEFAULT = os.path.join(EXAMPLES, "default.yaml")
PACKAGE = os.path.dirname(salto.__file__)  # the package under test: build tree or installed
STUB_PATH = os.path.join(PACKAGE, "__init__.pyi")

with open(STUB_PATH, encoding="utf-8") as _f:
    STUB_TEXT = _f.read()
STUB = ast.parse(STUB_TEXT)

# The public functions whose defaults come from the C++ options, and their group of
# salto._salto._DEFAULTS (built from default-constructed options in python/*.cpp).
DEFAULT_GROUPS = {
    "simulate": "simulate",
    "simulate_many": "simulate",
    "phase_split": "phase_split",
    "report": "report",
    "design": "design",
    "scan": "scan",
    "optimise": "optimise",
}
# Defaults that exist only in Python: a preset's name, an output switch, None for "not given".
PYTHON_ONLY_DEFAULTS = {"body": "one_arm_diver", "final_only": False, "free": (), "backward": False}


def public(name):
    return not name.startswith("_")


def stub_items():
    """{name: [nodes]} of the stub's top level, public names only (overloads share a name)."""
    items = {}
    for node in STUB.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names = [node.name]
        elif isinstance(node, ast.AnnAssign):
            names = [node.target.id]
        elif isinstance(node, ast.Assign):
            names = [t.id for t in node.targets]
        else:
            continue
        for n in names:
            if public(n):
                items.setdefault(n, []).append(node)
    return items


ITEMS = stub_items()
STUB_ALIASES = {t.id: node.value for node in STUB.body if isinstance(node, ast.Assign)
                for t in node.targets}


def runtime_public_names():
    return {n for n in dir(salto)
            if public(n) and not isinstance(getattr(salto, n), types.ModuleType)}


def stub_parameters(fn):
    """[(name, default or inspect.Parameter.empty)] of a stub function, self left out."""
    a = fn.args
    positional = a.posonlyargs + a.args
    defaults = [inspect.Parameter.empty] * (len(positional) - len(a.defaults)) + [
        ast.literal_eval(d) for d in a.defaults]
    out = list(zip([p.arg for p in positional], defaults))
    out += [(p.arg, inspect.Parameter.empty if d is None else ast.literal_eval(d))
            for p, d in zip(a.kwonlyargs, a.kw_defaults)]
    return [(n, d) for n, d in out if n != "self"]


def split_top_level(text):
    """text split at the commas outside brackets and quotes."""
    parts, depth, quote, current = [], 0, None, ""
    for c in text:
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(current)
            current = ""
            continue
        current += c
    if current.strip():
        parts.append(current)
    return [p.strip() for p in parts]


def runtime_parameters(obj, name):
    """[(name, default)] of a Python function (inspect) or a pybind11 function (the signature
    line that opens its docstring, "name(a: T, b: U = 1) -> R"), self left out."""
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        sig = None
    if sig is not None:
        return [(p.name, p.default) for p in sig.parameters.values() if p.name != "self"]
    first = (obj.__doc__ or "").split("\n", 1)[0]
    m = re.match(rf"^{re.escape(name)}\((.*)\) -> .*$", first)
    assert m, f"{name}: no pybind11 signature line in its docstring: {first!r}"
    out = []
    for part in split_top_level(m.group(1)):
        pname, _, rest = part.partition(":")
        _, eq, default = rest.partition(" = ")
        out.append((pname.strip(), ast.literal_eval(default) if eq else inspect.Parameter.empty))
    return [(n, d) for n, d in out if n != "self"]


def same_default(stub, runtime):
    return stub is inspect.Parameter.empty or (type(stub) is type(runtime) and stub == runtime)


# ----------------------------------------------------------------------------------------------
# names and signatures


def test_stub_and_module_have_the_same_public_names():
    stub = set(ITEMS)
    runtime = runtime_public_names()
    assert stub - runtime == set(), "in the stub only"
    assert runtime - stub == set(), "in the module only (add them to salto/__init__.pyi)"
    assert set(salto.__all__) == runtime


def test_stub_functions_match_the_runtime_signatures():
    functions = {n: nodes for n, nodes in ITEMS.items()
                 if all(isinstance(x, ast.FunctionDef) for x in nodes)}
    assert len(functions) >= 17
    for name, nodes in functions.items():
        runtime = runtime_parameters(getattr(salto, name), name)
        for fn in nodes:  # every overload
            stub = stub_parameters(fn)
            assert [n for n, _ in stub] == [n for n, _ in runtime], name
            for (pname, s), (_, r) in zip(stub, runtime):
                assert same_default(s, r), f"{name}({pname}): stub {s!r}, module {r!r}"


def test_the_plot_stub_matches_salto_plot():
    # salto.plot (plot.py) against its stub plot.pyi: the same public functions, parameters and
    # defaults
    import salto.plot as plot

    with open(os.path.join(PACKAGE, "plot.pyi"), encoding="utf-8") as f:
        tree = ast.parse(f.read())
    stub = {node.name: node for node in tree.body if isinstance(node, ast.FunctionDef)}
    runtime = {n: f for n, f in vars(plot).items()
               if public(n) and inspect.isfunction(f) and f.__module__ == plot.__name__}
    assert set(stub) == set(runtime)
    for name, fn in stub.items():
        s = stub_parameters(fn)
        r = runtime_parameters(runtime[name], name)
        assert [n for n, _ in s] == [n for n, _ in r], name
        for (pname, a), (_, b) in zip(s, r):
            assert same_default(a, b), f"plot.{name}({pname}): stub {a!r}, module {b!r}"


def stub_class(name):
    (node,) = ITEMS[name]
    assert isinstance(node, ast.ClassDef), name
    return node


def is_dataclass_stub(node):
    return any(isinstance(d, ast.Call) and getattr(d.func, "id", "") == "dataclass"
               for d in node.decorator_list)


def class_members(node):
    """{name: node} of a stub class body: fields, methods and properties."""
    out = {}
    for item in node.body:
        if isinstance(item, ast.AnnAssign):
            out[item.target.id] = item
        elif isinstance(item, ast.FunctionDef):
            out[item.name] = item
    return out


def test_stub_classes_match_the_runtime_classes():
    classes = [n for n, nodes in ITEMS.items() if isinstance(nodes[0], ast.ClassDef)]
    assert len(classes) >= 25
    for name in classes:
        node, cls = stub_class(name), getattr(salto, name)
        assert isinstance(cls, type), name
        members = class_members(node)
        if is_dataclass_stub(node):
            assert dataclasses.is_dataclass(cls), name
            assert cls.__dataclass_params__.frozen, name
            fields = [f.name for f in dataclasses.fields(cls) if public(f.name)]
            stub_fields = [n for n, m in members.items() if isinstance(m, ast.AnnAssign)]
            assert stub_fields == fields, name
            continue
        if issubclass(cls, BaseException):
            bases = {b.id for b in node.bases}
            assert {c.__name__ for c in cls.__bases__} == bases, name
            continue
        # a C++ class: its properties and methods, with the pybind11 signatures
        runtime = {n for n in dir(cls) if public(n)}
        assert set(members) == runtime, name
        for mname, m in members.items():
            attr = getattr(cls, mname)
            is_property = any(getattr(d, "id", "") == "property" for d in m.decorator_list)
            assert is_property == isinstance(attr, property), f"{name}.{mname}"
            if not is_property:
                stub = stub_parameters(m)
                got = runtime_parameters(attr, mname)
                assert [n for n, _ in stub] == [n for n, _ in got], f"{name}.{mname}"
            assert (attr.__doc__ or "").strip(), f"{name}.{mname} has no docstring"


def test_every_public_function_and_class_has_a_numpydoc_docstring():
    for name in sorted(runtime_public_names()):
        obj = getattr(salto, name)
        if not callable(obj):
            continue
        doc = inspect.getdoc(obj) or ""
        assert doc.strip(), f"{name} has no docstring"
        if isinstance(obj, type):
            if dataclasses.is_dataclass(obj) or obj in (salto.Dive, salto.KickModel):
                assert "Attributes\n----------" in doc, name
            continue
        params = [n for n, _ in runtime_parameters(obj, name)]
        if params:
            assert "Parameters\n----------" in doc, name
            for p in params:  # every parameter is described ("a, b : float" describes both)
                assert re.search(rf"^(\w+, )*{p}(, \w+)*( :|$)", doc, re.M), f"{name}: {p}"
        assert "Returns\n-------" in doc or name == "export_biomod", name


# ----------------------------------------------------------------------------------------------
# defaults from the C++ options


def test_defaults_are_the_cpp_options():
    defaults = salto._salto._DEFAULTS
    assert defaults["simulate"]["max_steps"] == salto.MAX_STEPS == 20_000_000
    for name, group in DEFAULT_GROUPS.items():
        cpp = defaults[group]
        for p in inspect.signature(getattr(salto, name)).parameters.values():
            if p.default is inspect.Parameter.empty or p.default is None:
                continue
            if p.name in PYTHON_ONLY_DEFAULTS:
                assert p.default == PYTHON_ONLY_DEFAULTS[p.name]
                continue
            assert p.name in cpp, f"{name}({p.name}): a default not read from the C++ options"
            assert type(p.default) is type(cpp[p.name]) and p.default == cpp[p.name], name
    # what the library's headers say (include/salto/simulate.hpp, design/designer.hpp, scan.hpp)
    assert defaults["simulate"]["rtol"] == 1e-11 and defaults["simulate"]["integrator"] == "rkf78"
    assert defaults["simulate"]["estimate_error"] is False and defaults["simulate"]["accuracy"] == 0
    assert defaults["design"]["flight_time"] == 1.7 and defaults["scan"]["l_step"] == 5.0


def test_the_defaults_are_not_literals_in_the_source():
    # each default of DEFAULT_GROUPS' functions is an expression reading _salto._DEFAULTS
    with open(os.path.join(PACKAGE, "__init__.py"), encoding="utf-8") as f:
        tree = ast.parse(f.read())
    checked = 0
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name in DEFAULT_GROUPS:
            args = node.args.args[len(node.args.args) - len(node.args.defaults):]
            for arg, default in zip(args, node.args.defaults):
                if arg.arg in PYTHON_ONLY_DEFAULTS or (
                        isinstance(default, ast.Constant) and default.value is None):
                    continue
                assert not isinstance(default, ast.Constant), f"{node.name}({arg.arg})"
                checked += 1
    assert checked >= 30


# ----------------------------------------------------------------------------------------------
# results hold values of the stub's types


class TypeChecker:
    """Checks values against annotations of the stub (ast nodes)."""

    ARRAYS = {"_FloatArray": np.float64, "_IntArray": np.int32, "_BoolArray": np.bool_}
    SCALARS = {"float": float, "int": int, "bool": bool, "str": str}

    def __init__(self):
        self.checked = set()

    def check(self, value, ann, where):
        if isinstance(ann, ast.BinOp):  # X | Y
            errors = []
            for side in (ann.left, ann.right):
                try:
                    return self.check(value, side, where)
                except AssertionError as e:
                    errors.append(str(e))
            raise AssertionError(" and ".join(errors))
        if isinstance(ann, ast.Constant) and ann.value is None:
            assert value is None, f"{where}: {value!r} is not None"
            return
        if isinstance(ann, ast.Subscript):
            container = ann.value.id
            args = ann.slice.elts if isinstance(ann.slice, ast.Tuple) else [ann.slice]
            if container == "list":
                assert type(value) is list, f"{where}: {type(value).__name__}, not list"
                for k, v in enumerate(value):
                    self.check(v, args[0], f"{where}[{k}]")
                return
            if container == "dict":
                assert type(value) is dict, f"{where}: {type(value).__name__}, not dict"
                for k, v in value.items():
                    self.check(k, args[0], f"{where} key")
                    self.check(v, args[1], f"{where}[{k!r}]")
                return
            if container == "tuple":
                assert type(value) is tuple and len(value) == len(args), where
                for k, (v, a) in enumerate(zip(value, args)):
                    self.check(v, a, f"{where}[{k}]")
                return
            raise AssertionError(f"{where}: the test cannot check {ast.unparse(ann)}")
        name = ann.id
        if name == "Any":
            return
        if name in self.ARRAYS:
            assert isinstance(value, np.ndarray), f"{where}: {type(value).__name__}, not ndarray"
            assert value.dtype == self.ARRAYS[name], f"{where}: dtype {value.dtype}"
            return
        if name in self.SCALARS:
            assert type(value) is self.SCALARS[name], \
                f"{where}: {type(value).__name__} {value!r}, not {name}"
            return
        if name in STUB_ALIASES:
            return self.check(value, STUB_ALIASES[name], where)
        cls = getattr(salto, name)
        assert type(value) is cls, f"{where}: {type(value).__name__}, not {name}"
        self.checked.add(name)
        for fname, member in class_members(stub_class(name)).items():
            if isinstance(member, ast.AnnAssign):
                self.check(getattr(value, fname), member.annotation, f"{where}.{fname}")
            elif any(getattr(d, "id", "") == "property" for d in member.decorator_list):
                self.check(getattr(value, fname), member.returns, f"{where}.{fname}")


def returns(function):
    """The return annotation of a stub function (the first overload's)."""
    return ITEMS[function][0].returns


@pytest.fixture(scope="module")
def results():
    dive = salto.load(DEFAULT)
    sim = salto.simulate(dive, samples=50, estimate_error=True)  # the optional classes too
    return {
        "simulate": sim,
        "simulate_many": salto.simulate_many([dive], samples=3, progress=False),
        "segment_frames": salto.segment_frames(dive, 0.1, [1, 0, 0, 0]),
        "body": salto.body(DEFAULT),
        "top": salto.top([14.3, 13.7, 0.9], [0, 60, 5]),
        "kick": salto.kick(),
        "phase_split": salto.phase_split(dive, salto.simulate(dive, samples=400)),
        "design": salto.design(twists=2),
        "scan": salto.scan(l_min=40, l_max=80, l_step=20, max_twists=2, progress=False),
        "optimise": salto.optimise(maximise="twists", free="right_arm_abduction", robust=20,
                                   samples=4, global_points=6, local_starts=1,
                                   local_evaluations=8, progress=False),
        "load": dive,
        "load_body": salto.load_body(DEFAULT),
    }


def test_results_are_instances_of_the_stubs_classes_with_the_stubs_types(results):
    checker = TypeChecker()
    for function, value in results.items():
        checker.check(value, returns(function), function)
    final_only = salto.simulate_many([DEFAULT], progress=False, final_only=True)
    checker.check(final_only, ITEMS["simulate_many"][1].returns, "final_only")
    assert results["phase_split"].stages is not None  # the five-stage classes are reached too
    result_classes = {n for n in ITEMS if isinstance(ITEMS[n][0], ast.ClassDef)
                      and is_dataclass_stub(ITEMS[n][0])}
    assert result_classes - checker.checked == set(), "result classes no test result reaches"
    assert {"Dive", "KickModel"} <= checker.checked


def test_results_keep_their_fields_read_only_and_by_vars(results):
    r = results["simulate"]
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.final.twists = 0
    assert vars(r.diagnostics).keys() == dataclasses.asdict(r.diagnostics).keys()
    assert vars(r.diagnostics.error_estimate) == dataclasses.asdict(r.diagnostics.error_estimate)
    assert "_native" not in repr(r) and "FinalState(time=" in repr(r)
    frames = results["segment_frames"]
    assert frames["com"] is frames.com
    with pytest.raises(KeyError):
        frames["nope"]


def test_the_literals_of_the_stub_are_the_module_s():
    # the integrators of _Integrator are those the module accepts, and no more
    names = [ast.literal_eval(e) for e in STUB_ALIASES["_Integrator"].slice.elts]
    with pytest.raises(ValueError) as info:
        salto.simulate(DEFAULT, integrator="euler")
    assert re.findall(r"'(\w+)'", str(info.value).split(";")[0]) == names
    kinds = [ast.literal_eval(e)
             for e in class_members(stub_class("DesignError"))["kind"].annotation.slice.elts]
    assert "unreachable" in kinds and len(kinds) == 7


# ----------------------------------------------------------------------------------------------
# shipped, and usable by a type checker


def test_the_stub_and_py_typed_are_shipped_beside_the_package():
    assert os.path.isfile(os.path.join(PACKAGE, "py.typed"))
    for stub in ("__init__.pyi", "plot.pyi"):
        with open(os.path.join(SOURCE, "python", "salto", stub), encoding="utf-8") as source, \
                open(os.path.join(PACKAGE, stub), encoding="utf-8") as shipped:
            assert source.read() == shipped.read(), f"the package's {stub} is not the source's: rebuild"


GOOD_USAGE = '''
import numpy as np
import numpy.typing as npt

import salto
import salto.plot

dive: salto.Dive = salto.load("examples/default.yaml")
r: salto.SimulationResult = salto.simulate(dive, samples=10, rtol=1e-9, integrator="dopri5")
twists: float = r.final.twists
L: npt.NDArray[np.float64] = r.samples.L
moving: list[str] = r.intervals[0].moving
batch: list[salto.SimulationResult] = salto.simulate_many([dive, "x.yaml"], threads=2)
finals: salto.FinalStates = salto.simulate_many([dive], final_only=True)
k: salto.KickModel = salto.kick(momentum=[0, 60, 0])
period: float = k.orbit.period
p: salto.PhaseSplit = salto.phase_split(dive, r)
tau: npt.NDArray[np.float64] | None = None if p.stages is None else p.stages.tau
d: salto.DesignResult = salto.design(twists=2, moves=["right_arm_abduction:180:0"])
s: salto.ScanResult = salto.scan(max_twists=2, progress=lambda done, total: None)
csv: str = salto.scan_csv(s)
coded: salto.ScanResult = salto.scan("human", code="42/", direction="back", half_twists=True)
halves: npt.NDArray[np.int32] = coded.rows.half_twists
o: salto.OptimiseResult = salto.optimise(code="42/", direction="back", minimise="effort",
                                         free="right_arm_abduction")
b: salto.BodySummary = salto.body(dive, at=0.1)
parent: str | None = b.segments[0].parent
figure = salto.plot.poses(dive, r, frames=5, world=True)
written: list[str] = salto.plot.make_all("x.yaml", "out", formats=["png"])
try:
    salto.design(twists=9)
except salto.DesignError as e:
    kind: str = e.kind
'''

BAD_USAGE = {
    "r.final.twist": "has no attribute",  # a misspelt field
    "salto.simulate(dive, integrator='euler')": "integrator",  # not a known integrator
    "salto.simulate(dive, rtol='tight')": "rtol",
    "salto.scan(code='42/', direction='backward')": "direction",  # a FIG code's is "back"
    "len(salto.simulate_many([dive], final_only=True))": "FinalStates",
    "salto.plot.angles(r, frames=3)": "frames",  # angles takes no frames
    "salto.plot.make_all('x.yaml', 'out', samples='many')": "samples",
}


def mypy(tmp_path, text):
    path = tmp_path / "usage.py"
    path.write_text(text)
    env = dict(os.environ, MYPYPATH=os.path.dirname(PACKAGE))
    return subprocess.run([sys.executable, "-m", "mypy", "--strict", "--no-incremental",
                           "--cache-dir", os.devnull, str(path)],
                          capture_output=True, text=True, env=env, cwd=tmp_path)


def test_mypy_strict_accepts_typed_use_and_rejects_wrong_use(tmp_path):
    ok = mypy(tmp_path, GOOD_USAGE)
    assert ok.returncode == 0, ok.stdout + ok.stderr
    bad = GOOD_USAGE + "".join(f"\nx{k} = {line}" for k, line in enumerate(BAD_USAGE))
    out = mypy(tmp_path, bad)
    assert out.returncode == 1, out.stdout + out.stderr
    lines = GOOD_USAGE.count("\n") + 1
    for k, (line, word) in enumerate(BAD_USAGE.items()):
        errors = [e for e in out.stdout.splitlines() if f"usage.py:{lines + k + 1}:" in e]
        assert errors and word in " ".join(errors), (line, out.stdout)
