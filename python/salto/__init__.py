"""salto: twisting somersaults of shape-changing bodies.

    import salto
    dive = salto.load("examples/default.yaml")
    result = salto.simulate(dive, samples=200)
    result.final.twists, result.samples.t, result.samples.L     # numpy arrays

Results mirror the JSON of `salto simulate --json` (docs/results.md): somersaults and twists in
turns, tilts in degrees, everything else SI. The theory (salto.top, salto.kick,
salto.phase_split, salto.report) and the designer (salto.design, salto.scan) use the units of
the library: SI, angles in rad, solid angles in sr. docs/python.md is the reference.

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
from types import SimpleNamespace as _SimpleNamespace

from ._salto import (
    BatchError,
    DesignError,
    Dive,
    DiveFileError,
    KickModel,
    SimulationError,
    expand,
    load,
    parse,
    segment_frames,
)
from . import _salto
from ._salto import __version__

__all__ = [
    "Dive", "KickModel", "DiveFileError", "SimulationError", "BatchError", "DesignError",
    "load", "parse", "expand", "dive_from_dict", "simulate", "simulate_many", "top", "kick",
    "phase_split", "report", "design", "scan", "scan_csv", "segment_frames", "Namespace",
    "PRESETS", "MAX_STEPS", "body", "load_body", "export_biomod",
]

PRESETS = ("one_arm_diver", "human")


class Namespace(_SimpleNamespace):
    """A result: attribute access to its fields (SimpleNamespace). Fields whose names start
    with an underscore hold the library's own result and stay out of repr()."""

    def __repr__(self):
        items = ", ".join(f"{k}={v!r}" for k, v in vars(self).items() if not k.startswith("_"))
        return f"{type(self).__name__}({items})"


def _wrap(value):
    if isinstance(value, dict):
        return Namespace(**{k: _wrap(v) for k, v in value.items()})
    if isinstance(value, list):
        return [_wrap(v) for v in value]
    return value


def _dive(dive):
    """A Dive, or a path to a dive file loaded as one."""
    return dive if isinstance(dive, Dive) else load(_os.fspath(dive))


def _body(body):
    """A preset name ("one_arm_diver", "human") as it is, a Dive, or a dive file loaded."""
    if isinstance(body, str) and body in PRESETS:
        return body
    return _dive(body)


def _moves(moves):
    """moves as (coordinate, from, to) in rad, from (coordinate, from_deg, to_deg) tuples or
    "COORD:FROM_DEG:TO_DEG" strings (the command line's --move)."""
    if moves is None:
        return []
    if isinstance(moves, (str, tuple)):
        moves = [moves]
    out = []
    for item in moves:
        if isinstance(item, str):
            parts = item.split(":")
            if len(parts) != 3 or not parts[0]:
                raise ValueError(f"moves: found '{item}'; expected COORD:FROM_DEG:TO_DEG, "
                                 "e.g. right_arm_abduction:180:0")
            item = parts
        try:
            coordinate, from_deg, to_deg = item
            from_deg, to_deg = float(from_deg), float(to_deg)
        except (TypeError, ValueError):
            raise ValueError(f"moves: found {item!r}; expected (COORD, FROM_DEG, TO_DEG), "
                             "e.g. ('right_arm_abduction', 180, 0)") from None
        out.append((str(coordinate), _deg_to_rad(from_deg), _deg_to_rad(to_deg)))
    return out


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


def _result(pair):
    d, native = pair
    r = _wrap(d)
    r._native = native
    return r


MAX_STEPS = _salto.DEFAULT_MAX_STEPS  # the library's step limit (SimulateOptions::max_steps)


def simulate(dive, samples=0, rtol=1e-10, integrator="rkf78", max_steps=MAX_STEPS,
             integrate_rigid=False):
    """Simulate a Dive (or a dive file's path) as `salto simulate` does.

    samples: N evenly spaced samples from take-off to entry, both included (0: none; they never
    change the final state). rtol: local error tolerance per step, 1e-15 .. 1e-2. integrator:
    "rkf78" (Runge-Kutta-Fehlberg 7(8), the default), "cash_karp54", "dopri5" or
    "bulirsch_stoer" (docs/performance.md compares them). max_steps: accepted plus rejected
    steps before SimulationError. integrate_rigid: integrate the stages without moves too
    instead of solving them in closed form (`--integrate-rigid`).

    Returns a result with the fields of the JSON (docs/results.md): dive, final (time,
    quaternion q_WB [w, x, y, z], angular_momentum_body L_B, somersaults and twists in turns,
    tilt_deg, dynamic_phase), max_tilt_deg, intervals, diagnostics, samples (t, L (N x 3),
    q (N x 4), somersault, tilt, twist). Raises SimulationError when the dive cannot be
    simulated. The GIL is released while it runs.
    """
    return _result(_salto._simulate(_dive(dive), int(samples), float(rtol), integrator,
                                    int(max_steps), bool(integrate_rigid)))


def simulate_many(dives, samples=0, rtol=1e-10, integrator="rkf78", max_steps=MAX_STEPS,
                  threads=0, progress=None, final_only=False, integrate_rigid=False):
    """Simulate many dives on `threads` threads (0: one per core); result k belongs to
    dives[k] and is the same, bit for bit, as simulate(dives[k], ...) for every thread count.

    dives: Dives or paths. progress: None shows a bar on sys.stderr when it is a terminal,
    False none, True always, a callable gets (done, total) from time to time (at most every
    50 ms, always for the last dive). Ctrl-C stops the batch (KeyboardInterrupt). Raises
    BatchError ("dive K: why", attribute index) for the first dive that cannot be simulated.

    final_only=True (samples must be 0) returns instead one object of arrays over the dives,
    the fields of a result's `final`: time (N,), quaternion (N, 4), angular_momentum_body
    (N, 3), somersaults, twists (turns), tilt_deg, dynamic_phase (N,); the same numbers, without
    building a result per dive (for batches of millions).
    """
    dives = [_dive(d) for d in dives]
    if final_only:
        if samples:
            raise ValueError("final_only takes no samples")
        return _wrap(_run_with_progress(progress, "simulate", lambda callback:
                                        _salto._simulate_many_final(
                                            dives, float(rtol), integrator, int(max_steps),
                                            int(threads), callback, bool(integrate_rigid))))
    pairs = _run_with_progress(progress, "simulate", lambda callback: _salto._simulate_many(
        dives, int(samples), float(rtol), integrator, int(max_steps), int(threads), callback,
        bool(integrate_rigid)))
    return [_result(p) for p in pairs]


def load_body(path):
    """A body on its own or in a dive, as `salto body` reads it: a .bioMod model, a Yeadon
    measurement file or a dive file. A bare body is a Dive with no motion and zero duration.
    What loading noticed is a UserWarning."""
    return _salto._load_body(_os.fspath(path))


def body(source, at=0.0):
    """What a body is at time `at` (s) of its dive, as `salto body --json` (docs/results.md):
    fields mass (kg), com (m, in B), inertia (3x3, kg m^2, about the com), principal_moments
    (ascending), principal_axes (one unit vector per moment), segments (name, parent, mass,
    com, principal_moments), coordinates (rad), time. `source` is a Dive or a path (a dive file,
    a .bioMod model or a Yeadon measurement file)."""
    dive = source if isinstance(source, Dive) else load_body(source)
    return _wrap(_json.loads(_salto._body_json(dive, float(at))))


def export_biomod(source, path):
    """Writes the body of `source` (a Dive or a path, as for body()) to `path` as a .bioMod model
    that salto reads back to the same body, as `salto export --biomod`."""
    dive = source if isinstance(source, Dive) else load_body(source)
    text = _salto._biomod_text(dive)
    with open(_os.fspath(path), "w", encoding="utf-8") as out:
        out.write(text)


def top(inertia, momentum):
    """The rigid Euler top in closed form, as `salto top --json`: principal moments J (kg m^2)
    along body x, y, z and L_B (kg m^2/s). Fields energy (J), period (s), solid_angle (sr,
    relative to the equator), rotation (rad about l per period, Montgomery, unwrapped),
    rotation_number, family ("around_smallest", "around_largest", "separatrix", "spherical",
    "at_rest"), axis (0, 1, 2: the body axis the orbit encircles; -1 none), steady, momentum
    (l), cap_solid_angle (sr), m (elliptic parameter), h (distance from the separatrix)."""
    return Namespace(**_salto._top(list(map(float, inertia)), list(map(float, momentum))))


def kick(body="one_arm_diver", moves=None, momentum=None, before=None, after=None):
    """The kick model of one shape change (the paper's section 3; theory/kick.hpp): the move
    made instantaneous along the straight path in shape space from `before` to `after`.

    body: "one_arm_diver", "human", a Dive or a dive file. The shape change is, in order of
    precedence: before and after (rad; {coordinate: angle} with the others 0, or every
    coordinate's angle in order); moves as for design() (degrees; from = stage 1, to =
    stage 3); a preset's own technique (the one-armed diver's arm 180 -> 0 degrees); a dive's
    first move (its shapes at the start and the end of the first interval in which a coordinate
    moves). momentum: L_s, kg m^2/s in B, before the kick; default the dive's take-off momentum,
    or (0, 1, 0) for a preset (the model scales: energies ~ l^2, times ~ 1/l).

    Returns a KickModel: l, I_s, I_t, L_s, L_t, R, phase_vector, kick_phase, planar, chi,
    planar_tilt, P, psi, J, L_J, steady_start, E_s, E_t, orbit, T_t, S, rotation, twisting, and
    the Theorem and its corollaries as methods: somersault_angle(tau1_plus_tau5, twists),
    pure_twisting_somersaults(twists), pure_twisting_twists(somersaults),
    flight_time(somersaults, twists), somersaults(flight_time, twists),
    twists(flight_time, somersaults). Somersaults in turns, twists in periods of stage 3.
    """
    body = _body(body)
    return _salto._kick(body, None if moves is None else _moves(moves), before, after,
                        None if momentum is None else [float(x) for x in momentum])


def phase_split(dive, result=None, samples=2000, rtol=1e-12, stencil_points=8):
    """The somersault of a simulated dive split into dynamic and geometric phases (Cabrera's
    formula, theory/phase_split.hpp), and for a dive with the paper's five stages the theorem
    and the master formula term by term: what `salto report` prints, as numbers.

    result: a simulate() result of this dive with samples (>= 2; 1000 or more for ~1e-10 rad);
    None simulates as `salto report` does (samples 2000, rtol 1e-12). stencil_points: nodes of
    the local interpolant of the geometric phase, 2 .. 12.

    Returns: l, duration, dynamic_phase, geometric_phase, geometric_phase_error,
    somersault_change, twist_change, residual (rad), samples, intervals (per interval: start,
    end, duration, moving, mean_energy, dynamic_phase, geometric_phase, geometric_phase_error,
    somersault_change, twist_change, residual, nodes), five_stage, structure_note, stages
    (None unless five_stage: tau, mean_energy, dynamic_phase, geometric_phase per stage;
    somersault_energy E_s, twist_energy E_t, twist_period T_t, solid_angle S, twists n,
    correction_solid_angle S_-, kick_phase, shape_change_phase, theorem_somersault, master_rhs,
    master_somersault, ...), table (the text of salto report). Angles in rad, energies in J.
    """
    dive = _dive(dive)
    if result is None:
        result = simulate(dive, samples=samples, rtol=rtol)
    native = getattr(result, "_native", None)
    if native is None:
        raise TypeError("result must come from salto.simulate or salto.simulate_many")
    return _wrap(_salto._phase_split(dive, native, int(stencil_points)))


def report(dive, samples=2000, rtol=1e-12):
    """The text `salto report FILE` prints: the dive's name and its phase split table (see
    phase_split), simulated with `samples` samples at `rtol`."""
    return _salto.report(_dive(dive), int(samples), float(rtol))


def design(body="one_arm_diver", somersaults=1.5, twists=1, flight_time=1.7, move_time=0.25,
           moves=None, profile="cosine", return_timing="auto", split=0.0, name=None):
    """Design a twisting somersault, as `salto design`: find the take-off momentum l and the
    stage timings tau1..tau5 that make `somersaults` turns and `twists` whole twists in a flight
    of `flight_time` s (docs/design.md).

    body: "one_arm_diver", "human" (each with its technique), a Dive or a dive file (then moves
    is required, and the coordinates it does not name hold the dive's take-off angles). moves:
    the twist-starting move, a list of (coordinate, from_deg, to_deg) or "COORD:FROM:TO"
    strings (degrees, as --move; from = to holds a coordinate); it replaces a preset's
    technique. move_time: s, each move. profile: "cosine", "quintic", "linear".
    return_timing: "auto", "mirror" (tau4 = tau2) or "adjust" (tau4 solved for). split: share
    of the pure somersault before the twist, 0..1. name: the designed dive's name.

    Returns: dive (the designed Dive; salto.expand(dive) is the file `salto design` writes,
    without its comment lines), l (kg m^2/s, L_B(0) = (0, l, 0)), timings (tau1 .. tau5,
    flight_time, s), return_adjusted, kick_l (the kick model's l), kick (the kick estimate for
    l = 1: tilt, somersault_inertia, e_s, e_t, period, solid_angle, rotation, twisting), terms
    (master formula: E_s, E2_mean, E_t, E4_mean, S, S_minus, dynamic), check (the dive simulated
    as salto.simulate does), somersault_error, twist_error, off_axis (rad), simulations.
    Raises DesignError with the command line's message when no such dive exists.
    """
    return _wrap(_salto._design(_body(body), float(somersaults), int(twists), float(flight_time),
                                float(move_time), _moves(moves), profile, return_timing,
                                float(split), name))


def scan(body="one_arm_diver", somersaults=1.5, max_twists=4, l_min=40.0, l_max=160.0,
         l_step=5.0, flight_min=1.5, flight_max=2.0, move_time=0.25, moves=None,
         profile="cosine", return_timing="auto", split=0.0, threads=0, progress=None):
    """Flight time against angular momentum for 0..max_twists twists, as `salto scan`: for each
    n and each l of l_min, l_min + l_step, .. l_max (kg m^2/s), the flight time that gives
    `somersaults` turns (docs/design.md). body, moves, move_time, profile, return_timing, split
    as for design(). threads: 0 one per core; the result does not depend on it. progress: as for
    simulate_many. Ctrl-C stops the scan.

    Returns: rows (numpy arrays, n-major then increasing l: twists, l, flight_time,
    pure_somersault, tau3, tau4 (s; NaN where undefined), feasible (bool)), limits (per n:
    twists, reachable, min_somersaults, l_max, limit, min_flight_time, fits_range, l_low,
    l_high, reason), max_feasible_twists (largest n whose shortest flight fits
    [flight_min, flight_max]; -1 none), options. scan_csv(result) is the CSV of the command.
    """
    body = _body(body)
    moves = _moves(moves)

    def run(callback):
        return _salto._scan(body, float(somersaults), int(max_twists), float(l_min), float(l_max),
                            float(l_step), float(flight_min), float(flight_max), float(move_time),
                            moves, profile, return_timing, float(split), int(threads), callback)

    return _result(_run_with_progress(progress, "scan", run))


def scan_csv(result):
    """The CSV that `salto scan` prints for the same options (header
    "twists,l,flight_time,pure_somersault,tau3,tau4,feasible", shortest round-trip numbers, nan
    where undefined)."""
    return _salto._scan_csv(result._native)


def dive_from_dict(d, name="<dict>", folder="."):
    """A Dive from plain dicts and lists with the keys of a dive file (docs/dive-file.md), for
    example Dive.to_dict()'s, validated as a dive file is, with its messages (DiveFileError);
    `name` labels the messages (line numbers count in the JSON text of d, indent 1), `folder`
    resolves CSV paths. numpy arrays and numbers are accepted."""

    def plain(x):
        if hasattr(x, "tolist"):
            return x.tolist()
        raise TypeError(f"dive_from_dict: {type(x).__name__} is no dive-file value")

    return parse(_json.dumps(d, indent=1, default=plain), name, folder)
