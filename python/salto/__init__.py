"""salto: twisting somersaults of shape-changing bodies.

    import salto
    dive = salto.load("examples/default.yaml")
    result = salto.simulate(dive, samples=200)
    result.final.twists, result.samples.t, result.samples.L     # numpy arrays

Results are typed, frozen classes (SimulationResult, PhaseSplit, DesignResult, ScanResult, ...)
whose fields mirror the JSON of `salto simulate --json` (docs/results.md): somersaults and twists
in turns, tilts in degrees, everything else SI. The theory (salto.top, salto.kick,
salto.phase_split, salto.report), the designer (salto.design, salto.scan) and the optimiser
(salto.optimise) use the units of the library: SI, angles in rad, solid angles in sr. L_B is
the angular momentum about the CoM in the body frame B, kg m^2/s; q_WB = (w, x, y, z) maps
body to world vectors. The package ships type stubs (__init__.pyi, py.typed); docs/python.md is
the reference.

Errors are Python exceptions with the command line's messages: DiveFileError (a ValueError:
a rejected dive file), SimulationError (a RuntimeError: a valid dive that cannot be
simulated), BatchError (a SimulationError naming the dive of a batch), DesignError (a
ValueError: no such dive, or a request out of range). Long runs release the GIL; scans and
batches run on threads, show a progress bar on a terminal and stop on Ctrl-C.
"""

import json as _json
import math as _math
import os as _os
import sys as _sys

from . import _salto
from ._results import (
    BodyAngles,
    BodySummary,
    DesignResult,
    DesignTarget,
    Diagnostics,
    ErrorEstimate,
    EulerTopOrbit,
    FinalState,
    FinalStates,
    FiveStageSplit,
    Interval,
    IntervalPhase,
    KickEstimate,
    MasterFormulaTerms,
    EntryErrorSummary,
    OptimiseHistory,
    OptimiseParameter,
    OptimiseResult,
    PhaseSplit,
    Samples,
    ScanOptions,
    ScanResult,
    ScanRows,
    SegmentFrames,
    SegmentSummary,
    SimulationResult,
    Timings,
    TwistLimit,
    TwistsTried,
)
from ._results import build as _build
from ._salto import (
    BatchError,
    DesignError,
    Dive,
    DiveFileError,
    KickModel,
    SimulationError,
    __version__,
    expand,
    load,
    parse,
)

__all__ = [
    # dives, simulation, theory, designer
    "Dive", "KickModel", "DiveFileError", "SimulationError", "BatchError", "DesignError",
    "load", "parse", "expand", "dive_from_dict", "simulate", "simulate_many", "top", "kick",
    "phase_split", "report", "design", "scan", "scan_csv", "optimise", "segment_frames", "body",
    "load_body", "export_biomod", "PRESETS", "MAX_STEPS",
    # result classes
    "SimulationResult", "FinalState", "Interval", "BodyAngles", "Diagnostics", "ErrorEstimate", "Samples",
    "FinalStates", "SegmentFrames", "BodySummary", "SegmentSummary", "EulerTopOrbit",
    "PhaseSplit", "IntervalPhase", "FiveStageSplit", "DesignResult", "DesignTarget", "Timings",
    "KickEstimate", "MasterFormulaTerms", "ScanResult", "ScanRows", "TwistLimit", "ScanOptions",
    "OptimiseResult", "OptimiseParameter", "OptimiseHistory", "TwistsTried", "EntryErrorSummary",
]

PRESETS = ("one_arm_diver", "human")

# The defaults of the signatures below, from default-constructed C++ options
# (salto::SimulateOptions, design::Target, design::Technique, design::DesignOptions,
# design::ScanOptions, theory::PhaseSplitOptions, ParallelOptions).
_SIMULATE = _salto._DEFAULTS["simulate"]
_PHASE_SPLIT = _salto._DEFAULTS["phase_split"]
_REPORT = _salto._DEFAULTS["report"]
_DESIGN = _salto._DEFAULTS["design"]
_SCAN = _salto._DEFAULTS["scan"]
_OPTIMISE = _salto._DEFAULTS["optimise"]

MAX_STEPS = _SIMULATE["max_steps"]  # the library's step limit (SimulateOptions::max_steps)


def _dive(dive):
    """A Dive, or a path to a dive file loaded as one."""
    return dive if isinstance(dive, Dive) else load(_os.fspath(dive))


def _body(body):
    """A preset name ("one_arm_diver", "human") as it is, a Dive, or a dive file loaded."""
    if isinstance(body, str) and body in PRESETS:
        return body
    return _dive(body)


def _items(moves, what, fields, example):
    """moves as tuples of float fields after a coordinate name, from tuples or the command
    line's "COORD:F1:F2..." strings; `fields` names them (e.g. ("FROM_DEG", "TO_DEG")) and
    `example` is a valid tuple, both for the messages."""
    if moves is None:
        return []
    if isinstance(moves, (str, tuple)):
        moves = [moves]
    spelled = ":".join(("COORD",) + fields)
    out = []
    for item in moves:
        if isinstance(item, str):
            parts = item.split(":")
            if len(parts) != len(fields) + 1 or not parts[0]:
                raise ValueError(f"{what}: found '{item}'; expected {spelled}, "
                                 f"e.g. {':'.join(str(x) for x in example)}")
            item = parts
        try:
            coordinate, *numbers = item
            if len(numbers) != len(fields):
                raise ValueError
            numbers = [float(x) for x in numbers]
        except (TypeError, ValueError):
            raise ValueError(f"{what}: found {item!r}; expected ({', '.join(('COORD',) + fields)}), "
                             f"e.g. {example!r}") from None
        out.append((str(coordinate), *numbers))
    return out


def _moves(moves):
    """moves as (coordinate, from, to) in rad, from (coordinate, from_deg, to_deg) tuples or
    "COORD:FROM_DEG:TO_DEG" strings (the command line's --move)."""
    return [(c, _deg_to_rad(f), _deg_to_rad(t)) for c, f, t in
            _items(moves, "moves", ("FROM_DEG", "TO_DEG"), ("right_arm_abduction", 180, 0))]


def _actions(moves, what):
    """moves of an action as (coordinate, to, at, duration) with the angle in rad, from
    (coordinate, to_deg, at_s, duration_s) tuples or "COORD:TO_DEG:AT_S:DURATION_S" strings (the
    command line's --start and --stop)."""
    return [(c, _deg_to_rad(to), at, duration) for c, to, at, duration in
            _items(moves, what, ("TO_DEG", "AT_S", "DURATION_S"),
                   ("left_hip_abduction", -20, 0.1, 0.2))]


def _deg_to_rad(x):
    # the same product as the command line's --move (degrees times pi / 180)
    return x * (_math.pi / 180)


class _Bar:
    """The progress bar of the command line on sys.stderr: "label [#####.....] done/total",
    cleared when the run ends."""

    def __init__(self, label):
        self.label = label
        self.drawn = False

    def __call__(self, done, total):
        width = 30
        filled = width * done // total if total else width
        _sys.stderr.write(f"\r{self.label} [{'#' * filled}{'.' * (width - filled)}] {done}/{total}")
        _sys.stderr.flush()
        self.drawn = True

    def close(self):
        if self.drawn:
            _sys.stderr.write("\r\033[K")
            _sys.stderr.flush()


def _progress(progress, label):
    """The callback for a run: None (automatic) draws a bar when sys.stderr is a terminal,
    False none, a callable gets (done, total)."""
    if progress is None:
        isatty = getattr(_sys.stderr, "isatty", None)
        return _Bar(label) if isatty is not None and isatty() else None
    if progress is False:
        return None
    if progress is True:
        return _Bar(label)
    if not callable(progress):
        raise TypeError("progress must be None (automatic), False, True or a callable(done, total)")
    return progress


def _run_with_progress(progress, label, run):
    callback = _progress(progress, label)
    try:
        return run(callback)
    finally:
        if isinstance(callback, _Bar):
            callback.close()


def _simulation(pair):
    d, native = pair
    return _build(SimulationResult, d, _native=native)


def simulate(dive, samples=_SIMULATE["samples"], rtol=_SIMULATE["rtol"],
             integrator=_SIMULATE["integrator"], max_steps=MAX_STEPS,
             integrate_rigid=_SIMULATE["integrate_rigid"],
             estimate_error=_SIMULATE["estimate_error"], accuracy=_SIMULATE["accuracy"]):
    """Simulate a dive as `salto simulate` does.

    Parameters
    ----------
    dive : Dive or path-like
        The dive, or a dive file loaded with salto.load.
    samples : int, optional
        N evenly spaced samples from take-off to entry, both included; 0 none. They never
        change the final state.
    rtol : float, optional
        Local error tolerance per step, 1e-15 .. 1e-2.
    integrator : str, optional
        "rkf78" (Runge-Kutta-Fehlberg 7(8)), "cash_karp54", "dopri5" or "bulirsch_stoer"
        (docs/performance.md compares them).
    max_steps : int, optional
        Accepted plus rejected steps before SimulationError.
    integrate_rigid : bool, optional
        Integrate the stages without moves too instead of solving them in closed form
        (`--integrate-rigid`).
    estimate_error : bool, optional
        Estimate the final state's global error by a second solve at rtol / 100
        (diagnostics.error_estimate; `--error-estimate`). The results stay the first solve's.
    accuracy : float, optional
        rad, 1e-12 .. 1, or 0 for none: the final orientation's error target. rtol is tightened
        (down to 1e-13) until the error estimate meets it (`--accuracy`).

    Returns
    -------
    SimulationResult
        The fields of `salto simulate --json` (docs/results.md), bit for bit: final state
        (q_WB (w, x, y, z), L_B in kg m^2/s in B, somersaults and twists in turns, tilt in
        degrees), intervals, diagnostics, samples.

    Raises
    ------
    SimulationError
        The dive cannot be simulated (more than max_steps steps, a non-finite state), or the
        accuracy is out of reach.
    ValueError
        An option out of range or an unknown integrator.
    DiveFileError
        `dive` is a path to a rejected file.

    Notes
    -----
    The GIL is released while it runs.
    """
    return _simulation(_salto._simulate(_dive(dive), int(samples), float(rtol), integrator,
                                        int(max_steps), bool(integrate_rigid),
                                        bool(estimate_error), float(accuracy)))


def simulate_many(dives, samples=_SIMULATE["samples"], rtol=_SIMULATE["rtol"],
                  integrator=_SIMULATE["integrator"], max_steps=MAX_STEPS,
                  threads=_SIMULATE["threads"], progress=None, final_only=False,
                  integrate_rigid=_SIMULATE["integrate_rigid"]):
    """Simulate many dives with the same options on several threads.

    Result k belongs to dives[k] and is the same, bit for bit, as simulate(dives[k], ...)
    for every thread count.

    Parameters
    ----------
    dives : iterable of Dive or path-like
        The dives (paths are loaded with salto.load).
    samples, rtol, integrator, max_steps, integrate_rigid
        As for simulate.
    threads : int, optional
        Worker threads; 0 one per core.
    progress : None, bool or callable, optional
        None (default) draws the command line's bar on sys.stderr when it is a terminal, False
        none, True always; a callable is called as progress(done, total) with the GIL, at most
        every 50 ms and always at the end.
    final_only : bool, optional
        Return only the final states, as arrays over the dives (samples must be 0): for
        batches of millions, where a result object per dive costs more than the simulation.

    Returns
    -------
    list of SimulationResult or FinalStates
        One result per dive; with final_only one FinalStates of arrays (N,), (N, 4), (N, 3).

    Raises
    ------
    BatchError
        The smallest-index dive that cannot be simulated ("dive K: why", attribute index);
        nothing is returned then.
    KeyboardInterrupt
        Ctrl-C stops the batch after the dives in flight.
    ValueError
        An option out of range, threads < 0, or samples with final_only.
    """
    dives = [_dive(d) for d in dives]
    if final_only:
        if samples:
            raise ValueError("final_only takes no samples")
        return _build(FinalStates, _run_with_progress(progress, "simulate", lambda callback:
                                                      _salto._simulate_many_final(
                                                          dives, float(rtol), integrator,
                                                          int(max_steps), int(threads), callback,
                                                          bool(integrate_rigid))))
    pairs = _run_with_progress(progress, "simulate", lambda callback: _salto._simulate_many(
        dives, int(samples), float(rtol), integrator, int(max_steps), int(threads), callback,
        bool(integrate_rigid)))
    return [_simulation(p) for p in pairs]


def segment_frames(dive, t, q_WB):
    """The body posed at one instant, in the world frame relative to the whole-body CoM.

    salto.plot and the 3D view draw from it.

    Parameters
    ----------
    dive : Dive
        The dive whose motion gives the shape.
    t : float
        Time, s.
    q_WB : array_like, shape (4,)
        The orientation, world from body, (w, x, y, z).

    Returns
    -------
    SegmentFrames
        Per segment: names, parent indices, joint centres and CoMs in W (m), and the
        equivalent-inertia ellipsoid (principal axes in W as columns, semi-axes in m).
    """
    return _build(SegmentFrames, _salto._segment_frames(dive, float(t), q_WB))


def load_body(path):
    """Load a body on its own or in a dive, as `salto body` reads it.

    Parameters
    ----------
    path : path-like
        A .bioMod model, a Yeadon measurement file or a dive file.

    Returns
    -------
    Dive
        The body's dive; a bare body is a Dive with no motion and zero duration.

    Raises
    ------
    DiveFileError
        The file is unreadable or rejected.

    Warns
    -----
    UserWarning
        What loading noticed (a stadium the measurements could not form, a segment left out).
    """
    return _salto._load_body(_os.fspath(path))


def body(source, at=0.0):
    """What a body is at one instant of its dive, as `salto body --json` (docs/results.md).

    Parameters
    ----------
    source : Dive or path-like
        A dive, or a file as for load_body.
    at : float, optional
        Time in the dive, s, 0 .. duration.

    Returns
    -------
    BodySummary
        Mass (kg), CoM (m, in B), inertia about the CoM (kg m^2, in B), principal moments
        and axes, the segments and the coordinates' angles (rad), as lists of numbers.

    Raises
    ------
    ValueError
        `at` outside the flight.
    DiveFileError
        `source` is a path to a rejected file.
    """
    dive = source if isinstance(source, Dive) else load_body(source)
    return _build(BodySummary, _json.loads(_salto._body_json(dive, float(at))))


def export_biomod(source, path):
    """Write a body as a .bioMod model, as `salto export --biomod`.

    salto reads the file back to the same body.

    Parameters
    ----------
    source : Dive or path-like
        A dive, or a file as for load_body.
    path : path-like
        The file to write.

    Raises
    ------
    DiveFileError
        `source` is a path to a rejected file.
    OSError
        `path` cannot be written.
    """
    dive = source if isinstance(source, Dive) else load_body(source)
    text = _salto._biomod_text(dive)
    with open(_os.fspath(path), "w", encoding="utf-8") as out:
        out.write(text)


def top(inertia, momentum):
    """The rigid Euler top in closed form, as `salto top --json` (docs/theory.md).

    Parameters
    ----------
    inertia : array_like, shape (3,)
        Principal moments J along body x, y, z, kg m^2: 1e-9 .. 1e9, obeying the triangle
        inequality.
    momentum : array_like, shape (3,)
        L_B, kg m^2/s, in the principal frame: components at most 1e9, |L| = 0 or >= 1e-9.

    Returns
    -------
    EulerTopOrbit
        Energy (J), period (s, inf where infinite), solid angle (sr), rotation (rad per
        period), family, encircled axis, and the elliptic parameters.

    Raises
    ------
    ValueError
        "inertia: ..." or "momentum: ..." with `salto top`'s reason.
    """
    return _build(EulerTopOrbit,
                  _salto._top(list(map(float, inertia)), list(map(float, momentum))))


def kick(body="one_arm_diver", moves=None, momentum=None, before=None, after=None):
    """The kick model of one shape change (the paper's section 3, docs/theory-kick.md).

    The move is made instantaneous along the straight path in shape space from the stage-1
    shape to the stage-3 shape, taken, in order of precedence, from `before` and `after`,
    from `moves`, from a preset's own technique (the one-armed diver's right arm 180 -> 0
    degrees), or from a dive's first move (its shapes at the start and the end of the first
    interval in which a coordinate moves).

    Parameters
    ----------
    body : str, Dive or path-like, optional
        "one_arm_diver", "human", a Dive or a dive file.
    moves : sequence of (str, float, float) or str, optional
        As for design: (coordinate, from_deg, to_deg) or "COORD:FROM:TO", degrees; from is
        stage 1, to stage 3.
    momentum : array_like, shape (3,), optional
        L_s, L_B before the kick, kg m^2/s; default the dive's take-off momentum, or (0, 1, 0)
        for a preset (energies scale as l^2, times as 1/l, angles not at all).
    before, after : dict of str to float or sequence of float, optional
        The shapes, rad: {coordinate: angle} (the others 0) or every coordinate's angle in
        order. Both or neither.

    Returns
    -------
    KickModel
        The kick and the stage-3 Euler top, with the Theorem and its corollaries as methods.

    Raises
    ------
    ValueError
        An unknown body or coordinate, only one of before and after, a dive without moves.
    DesignError
        A technique the body cannot make (kind "bad_request").
    """
    body = _body(body)
    return _salto._kick(body, None if moves is None else _moves(moves), before, after,
                        None if momentum is None else [float(x) for x in momentum])


def phase_split(dive, result=None, samples=_PHASE_SPLIT["samples"], rtol=_PHASE_SPLIT["rtol"],
                stencil_points=_PHASE_SPLIT["stencil_points"]):
    """The somersault of a simulated dive split into its dynamic and geometric phases.

    Cabrera's formula (theory/phase_split.hpp, docs/theory-phase.md): the dynamic phase
    (1/l) int L.Omega dt and the geometric phase int sin(tilt) d(twist); for a dive with the
    paper's five stages, the Theorem and the master formula term by term. What `salto report`
    prints, as numbers.

    Parameters
    ----------
    dive : Dive or path-like
        The dive.
    result : SimulationResult, optional
        A simulate or simulate_many result of this dive with samples (>= 2; 1000 or more for
        ~1e-10 rad). None simulates with `samples` and `rtol`, as `salto report` does.
    samples : int, optional
        Samples when simulating.
    rtol : float, optional
        Tolerance when simulating.
    stencil_points : int, optional
        Nodes of the local interpolant of the geometric phase, 2 .. 12.

    Returns
    -------
    PhaseSplit
        The phases over the flight and per interval (rad), and the five-stage terms.

    Raises
    ------
    TypeError
        `result` does not come from salto.simulate or salto.simulate_many.
    ValueError
        Too few samples, or stencil_points out of range.
    """
    dive = _dive(dive)
    if result is None:
        result = simulate(dive, samples=samples, rtol=rtol)
    native = getattr(result, "_native", None)
    if native is None:
        raise TypeError("result must come from salto.simulate or salto.simulate_many")
    return _build(PhaseSplit, _salto._phase_split(dive, native, int(stencil_points)))


def report(dive, samples=_REPORT["samples"], rtol=_REPORT["rtol"]):
    """The text `salto report FILE` prints, byte for byte.

    Parameters
    ----------
    dive : Dive or path-like
        The dive.
    samples : int, optional
        Samples for the geometric phase, 50 .. 10000000.
    rtol : float, optional
        Integrator tolerance, 1e-15 .. 1e-2.

    Returns
    -------
    str
        The dive's name and its phase-split table (see phase_split) with, for a five-stage
        dive, the Theorem and the master formula.

    Raises
    ------
    ValueError
        samples or rtol out of range.
    """
    return _salto._report(_dive(dive), int(samples), float(rtol))


def design(body="one_arm_diver", somersaults=_DESIGN["somersaults"], twists=_DESIGN["twists"],
           flight_time=_DESIGN["flight_time"], move_time=_DESIGN["move_time"], moves=None,
           profile=_DESIGN["profile"], return_timing=_DESIGN["return_timing"],
           split=None, name=None, start=None, stop=None,
           contact_tilt=_DESIGN["contact_tilt"], direction=_DESIGN["direction"],
           plus_half_twist=_DESIGN["plus_half_twist"], code=None,
           joint_ranges=_DESIGN["joint_ranges"]):
    """Design a twisting somersault, as `salto design` (docs/design.md).

    Finds the take-off momentum l and the stage timings tau1 .. tau5 that make `somersaults`
    turns with `twists` whole twists in a flight of `flight_time`.

    Parameters
    ----------
    body : str, Dive or path-like, optional
        "one_arm_diver" or "human" (each with its technique), a Dive or a dive file (then
        `moves` is required, and the coordinates it does not name hold the dive's take-off
        angles).
    somersaults : float, optional
        m, turns (> 0).
    twists : int, optional
        n, whole twists (>= 0).
    flight_time : float, optional
        T_air, s.
    move_time : float, optional
        Duration of each move, s.
    moves : sequence of (str, float, float) or str, optional
        The twist-starting move: (coordinate, from_deg, to_deg) or "COORD:FROM:TO" strings,
        degrees, as --move; from = to holds a coordinate. It replaces a preset's technique.
    profile : str, optional
        "cosine", "quintic" or "linear".
    return_timing : str, optional
        "auto", "mirror" (tau4 = tau2) or "adjust" (tau4 solved for).
    split : float, optional
        Share of the pure somersault before the twist, 0 .. 1. None: 0, or what the code
        asks for (as --code without --split): a FIG code's twisting somersault sets it, a
        piked or tucked World Aquatics code takes 0.5. A split with a FIG code that places
        its twist is a DesignError (kind "bad_request").
    name : str, optional
        The designed dive's name.
    start : sequence of (str, float, float, float) or str, optional
        More moves of the twist-starting action: (coordinate, to_deg, at_s, duration_s) or
        "COORD:TO_DEG:AT_S:DURATION_S", as --start; at_s from the start of the action, in
        sequence or overlapping.
    stop : sequence of (str, float, float, float) or str, optional
        The twist-stopping action, as --stop; by default the start action mirrored in time.
    contact_tilt : float, optional
        Contact twist: L_B(0) tilted this many degrees off the somersault axis towards the head.
    direction : str, optional
        "forward" (L_B(0) = (0, l, 0)) or "backward" ((0, -l, 0)).
    plus_half_twist : bool, optional
        Half a twist more than `twists` (needs a stop action of its own to end on the axis).
    code : str, optional
        A World Aquatics or FIG dive code, as --code: it sets somersaults, twists,
        plus_half_twist and direction, for a piked or tucked code on the human preset (without
        moves) the piked or tucked technique, and for a FIG code that twists in a later
        somersault (802/: full out) the split that puts the twist there.
    joint_ranges : bool, optional
        Refuse a technique that takes a coordinate outside its range of motion (DesignError,
        kind "bad_request", with the angle and the range); False designs anyway, as
        --no-joint-ranges.

    On the human preset with its own technique (no moves, start, stop or contact_tilt), when
    that technique does not land the dive the designer tries the body's others in a fixed order
    and designs with the first that lands, as `salto design` (docs/design.md, "The search
    among techniques"); r.dive holds the technique chosen.

    Returns
    -------
    DesignResult
        The designed dive (salto.expand(r.dive) is the file `salto design` writes, without its
        comment lines), l (kg m^2/s, L_B(0) = (0, l, 0)), the timings (s), the kick estimate,
        the master formula's terms and the check simulation with its errors (rad).

    Raises
    ------
    DesignError
        No such dive, or a request out of range, with the command line's message; attribute
        kind.
    ValueError
        A malformed moves entry, an unknown profile, return_timing or body.
    """
    return _build(DesignResult, _salto._design(
        _body(body), float(somersaults), int(twists), float(flight_time), float(move_time),
        _moves(moves), profile, return_timing, None if split is None else float(split), name,
        _actions(start, "start"), _actions(stop, "stop"), _deg_to_rad(float(contact_tilt)),
        str(direction), bool(plus_half_twist), "" if code is None else str(code),
        bool(joint_ranges)))


def scan(body="one_arm_diver", somersaults=_SCAN["somersaults"], max_twists=_SCAN["max_twists"],
         l_min=_SCAN["l_min"], l_max=_SCAN["l_max"], l_step=_SCAN["l_step"],
         flight_min=_SCAN["flight_min"], flight_max=_SCAN["flight_max"],
         move_time=_SCAN["move_time"], moves=None, profile=_SCAN["profile"],
         return_timing=_SCAN["return_timing"], split=_SCAN["split"], threads=_SCAN["threads"],
         progress=None, code=None, direction=None, half_twists=_SCAN["half_twists"],
         joint_ranges=_SCAN["joint_ranges"], start=None, stop=None):
    """Flight time against angular momentum for 0 .. max_twists twists, as `salto scan`.

    For each n and each l of l_min, l_min + l_step, .. l_max, the flight time that gives
    `somersaults` turns, and the largest n whose shortest flight fits [flight_min,
    flight_max] (docs/design.md). The result does not depend on the thread count.

    Parameters
    ----------
    body, moves, move_time, profile, return_timing, split, start, stop
        As for design.
    somersaults : float, optional
        m, turns; leave at its default with a code (the code gives it).
    max_twists : int, optional
        N: rows for n = 0 .. N.
    l_min, l_max, l_step : float, optional
        The momenta, kg m^2/s.
    flight_min, flight_max : float, optional
        The flight-time range, s.
    threads : int, optional
        Worker threads; 0 one per core.
    progress : None, bool or callable, optional
        As for simulate_many.
    code : str, optional
        A World Aquatics dive number or FIG code, as --code: its somersaults, direction and
        somersault shape (piked and tucked on the human preset), rows every half twist for an
        odd number of half twists; max_twists must reach its twists.
    direction : "forward" or "back", optional
        The direction of a FIG code, as --direction (only with a FIG code).
    half_twists : bool, optional
        Rows every half twist, n = 0, 1/2, .. N, as --half-twists; odd ones need a technique
        with its own stop action (`stop`), else they are infeasible.
    joint_ranges : bool, optional
        Refuse a technique that takes a coordinate outside its range of motion; False scans
        anyway, as --no-joint-ranges.

    Returns
    -------
    ScanResult
        rows (columns as numpy arrays, with half_twists), limits per n, max_feasible_twists,
        max_feasible_half_twists, options; scan_csv(result) is the CSV of the command.

    Raises
    ------
    DesignError
        Bad ranges or a technique that does not fit (kind "bad_request"), a code that twists in
        more than one somersault (kind "bad_request"), or a somersault shape not piked or tucked
        enough for the code (kind "unreachable").
    ValueError
        A malformed code, a direction without a FIG code, somersaults given with a code, or
        max_twists below the code's twists.
    KeyboardInterrupt
        Ctrl-C stops the scan.
    """
    if code is None and direction is not None:
        raise ValueError("direction goes with a FIG code (it overrides the code's direction)")
    if code is not None and somersaults != _SCAN["somersaults"]:
        raise ValueError("code gives the somersaults: leave out somersaults")
    body = _body(body)
    moves = _moves(moves)
    start = _actions(start, "start")
    stop = _actions(stop, "stop")

    def run(callback):
        return _salto._scan(body, float(somersaults), int(max_twists), float(l_min), float(l_max),
                            float(l_step), float(flight_min), float(flight_max), float(move_time),
                            moves, profile, return_timing, float(split), int(threads), callback,
                            "" if code is None else str(code),
                            "" if direction is None else str(direction), bool(half_twists),
                            bool(joint_ranges), start, stop)

    d, native = _run_with_progress(progress, "scan", run)
    return _build(ScanResult, d, _native=native)


def optimise(body="one_arm_diver", somersaults=_OPTIMISE["somersaults"], twists=None,
             flight_time=_OPTIMISE["flight_time"], maximise=None, minimise=None, free=(),
             bounds=None, robust=None, samples=_OPTIMISE["samples"],
             min_move_time=_OPTIMISE["min_move_time"], max_move_time=_OPTIMISE["max_move_time"],
             global_points=_OPTIMISE["global_points"], local_starts=_OPTIMISE["local_starts"],
             local_evaluations=_OPTIMISE["local_evaluations"], seed=_OPTIMISE["seed"],
             backward=False, threads=_OPTIMISE["threads"], progress=None,
             move_timing=_OPTIMISE["move_timing"], code=None, direction=None):
    """Optimise the technique of a twisting somersault, as `salto optimise` (docs/optimise.md).

    Parameters
    ----------
    body : str, Dive or path-like, optional
        "one_arm_diver" or "human" (their techniques are the base), or a Dive or dive file (its
        take-off angles are the base).
    somersaults : float, optional
        m, turns.
    twists : int, optional
        n, for minimise and robust alone; leave out with maximise="twists".
    flight_time : float, optional
        T_air, s.
    maximise : "twists", optional
        The most whole twists that land, and the technique with the shortest flight for them.
    minimise : "tilt", "momentum" or "effort", optional
        At fixed twists. Give one of maximise, minimise, or robust alone.
    free : sequence of str
        The coordinates the optimiser moves.
    bounds : mapping of str to (float, float), optional
        Ranges replacing the defaults, degrees, as --bounds.
    robust : float, optional
        SIGMA_MS: minimise the expected entry error under normal timing errors of this size
        (ms), alone (fixed twists) or with maximise="twists".
    samples : int, optional
        Monte Carlo samples per candidate.
    min_move_time, max_move_time : float, optional
        The move time's range, s (every move's duration with move_timing="each").
    global_points, local_starts, local_evaluations, seed : int, optional
        The search (0 global points: 8 (d + 1)).
    backward : bool, optional
        Somersault backward (L_B(0) = (0, -l, 0)).
    threads : int, optional
        Worker threads; 0 one per core. The result does not depend on it.
    progress : None, bool or callable, optional
        As for simulate_many (counts evaluations).
    move_timing : "shared" or "each", optional
        One move time for all free coordinates (parameter "move_time"), or each free
        coordinate's move its own duration ("COORD.duration") and start relative to the first
        free coordinate's ("COORD.at"), as --move-timing.
    code : str, optional
        A World Aquatics dive number or FIG code instead of somersaults, twists and backward, as
        --code (straight or free position only: the optimiser designs in the layout shape). An
        odd number of half twists is refused with the designer's numbers (DesignError whose
        message starts with the code).
    direction : "forward" or "back", optional
        The direction of a FIG code, as --direction (only with a FIG code).

    Returns
    -------
    OptimiseResult
        The optimised dive, its parameters, objective and history.

    Raises
    ------
    DesignError
        No technique lands, or a request out of range, with the command line's message.
    ValueError
        Not exactly one objective, or twists given with maximise or missing without; a
        malformed code, a piked or tucked one, one without a twist for a fixed-twist
        objective, or somersaults, twists or backward given with a code; a direction without
        a FIG code.
    """
    if maximise is not None and maximise != "twists":
        raise ValueError(f"maximise: found {maximise!r}; expected 'twists'")
    if minimise is not None and minimise not in ("tilt", "momentum", "effort"):
        raise ValueError(f"minimise: found {minimise!r}; expected 'tilt', 'momentum' or 'effort'")
    if (maximise is None) == (minimise is None) and not (maximise is None and robust):
        raise ValueError("give one of maximise='twists', minimise='tilt'|'momentum'|'effort', or "
                         "robust=SIGMA_MS alone (the expected entry error at fixed twists)")
    if minimise is not None and robust:
        raise ValueError("robust optimises the expected entry error: use it alone or with "
                         "maximise='twists', not with minimise")
    objective = "twists" if maximise else (minimise or "entry_error")
    if code is not None:
        if twists is not None or somersaults != _OPTIMISE["somersaults"] or backward:
            raise ValueError("code gives the somersaults, twists and direction: leave out "
                             "somersaults, twists and backward")
    elif direction is not None:
        raise ValueError("direction goes with a FIG code (it overrides the code's direction)")
    elif objective == "twists" and twists is not None:
        raise ValueError("maximise='twists' searches the twists: leave out twists")
    elif objective != "twists" and twists is None:
        raise ValueError("minimise and robust optimise at fixed twists: give twists")
    if move_timing not in ("shared", "each"):
        raise ValueError(f"move_timing: found {move_timing!r}; expected 'shared' or 'each'")
    if isinstance(free, str):
        free = [free]
    deg = _math.pi / 180
    ranges = [(str(c), float(lo) * deg, float(hi) * deg) for c, (lo, hi) in (bounds or {}).items()]
    body = _body(body)

    def run(callback):
        return _salto._optimise(
            body, float(somersaults), int(twists or 0), float(flight_time), objective,
            [str(c) for c in free], ranges, float(robust or 0.0), int(samples),
            float(min_move_time), float(max_move_time), int(global_points), int(local_starts),
            int(local_evaluations), int(seed), bool(backward), int(threads), callback,
            move_timing, "" if code is None else str(code),
            "" if direction is None else str(direction))

    return _build(OptimiseResult, _run_with_progress(progress, "optimise", run))


def scan_csv(result):
    """The CSV that `salto scan` prints for the same options, byte for byte.

    Parameters
    ----------
    result : ScanResult
        A salto.scan result.

    Returns
    -------
    str
        Header "twists,l,flight_time,pure_somersault,tau3,tau4,feasible", then one line per
        row in shortest round-trip numbers, nan where undefined.
    """
    return _salto._scan_csv(result._native)


def dive_from_dict(d, name="<dict>", folder="."):
    """A Dive from plain values with the keys of a dive file (docs/dive-file.md).

    For example Dive.to_dict()'s, validated as a dive file is, with its messages; presets and
    _deg keys work too. A round trip of to_dict gives the same dive, bit for bit.

    Parameters
    ----------
    d : dict
        Dicts, lists, numbers and strings; numpy arrays and numbers are accepted.
    name : str, optional
        The file name the messages give; their line numbers count in json.dumps(d, indent=1).
    folder : str, optional
        Where the CSV files it names are read from.

    Returns
    -------
    Dive
        The validated dive.

    Raises
    ------
    DiveFileError
        The dict is rejected: "NAME:LINE: KEY: problem".
    TypeError
        A value that is not a dive-file value.
    """

    def plain(x):
        if hasattr(x, "tolist"):
            return x.tolist()
        raise TypeError(f"dive_from_dict: {type(x).__name__} is no dive-file value")

    return parse(_json.dumps(d, indent=1, default=plain), name, folder)
