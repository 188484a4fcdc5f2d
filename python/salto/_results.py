"""The result classes of salto: frozen dataclasses with typed fields, built from the
dictionaries of the C++ module (salto._salto), which mirror the JSON of docs/results.md.

Simulation results are in the units of `salto simulate --json`: somersaults and twists in turns,
tilts in degrees (names ending in _deg), everything else SI. The theory and the designer use the
library's units: SI, angles in rad, solid angles in sr, energies in J, momenta in kg m^2/s.
Vectors and tensors are numpy arrays in the body frame B (x forward, y left, z up) unless named
otherwise; q_WB = (w, x, y, z) maps body vectors to world vectors.

The classes are not slotted: vars(result) gives a dict of its fields (docs/python.md).
"""

from __future__ import annotations

import dataclasses
import typing
from typing import Any, Callable, Dict, List, Optional, Tuple, Type, TypeVar

import numpy as np
import numpy.typing as npt

from ._salto import Dive

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int32]
BoolArray = npt.NDArray[np.bool_]

_frozen = dataclasses.dataclass(frozen=True)


# ----------------------------------------------------------------------------------------------
# simulation


@_frozen
class BodyAngles:
    """The somersault, twist and tilt of the body at one instant (unwrapped).

    Attributes
    ----------
    somersaults : float
        Rotation about the fixed angular momentum, turns.
    twists : float
        Rotation about the body's long axis z_B, turns.
    tilt_deg : float
        Angle between the momentum and the body's x-z plane, degrees.
    """

    somersaults: float
    twists: float
    tilt_deg: float


@_frozen
class Interval:
    """One stage of a simulated dive: the flight between two consecutive move boundaries.

    Attributes
    ----------
    start, end : float
        The stage's times, s.
    moving : list of str
        The coordinates that change during the stage (empty: the body is rigid).
    mean_energy : float
        (1 / 2T) int L.Omega dt, J (the paper's E-bar).
    dynamic_phase : float
        (1 / l) int L.Omega dt, rad.
    angles_start, angles_end : BodyAngles
        The body's angles at the stage's start and end.
    """

    start: float
    end: float
    moving: List[str]
    mean_energy: float
    dynamic_phase: float
    angles_start: BodyAngles
    angles_end: BodyAngles


@_frozen
class ErrorEstimate:
    """The global error of the final state (simulate's estimate_error or accuracy): the
    reported solve against one at a tolerance 100 times tighter.

    Attributes
    ----------
    orientation : float
        Angle between the two final orientations q_WB, rad.
    momentum : float
        |L_B - L_B,ref| / l at the end (relative).
    somersaults, twists : float
        Differences of the final somersaults and twists, turns.
    tilt_deg : float
        Difference of the final tilts, degrees.
    rtol : float
        The reported solve's tolerance (tightened to meet an accuracy).
    reference_rtol : float
        The tolerance of the solve it is compared with.
    solves : int
        Solves made, the reported and the reference ones included.
    """

    orientation: float
    momentum: float
    somersaults: float
    twists: float
    tilt_deg: float
    rtol: float
    reference_rtol: float
    solves: int


@_frozen
class Diagnostics:
    """How the integration went.

    Attributes
    ----------
    momentum_drift : float
        Largest |q L_B q* - l_W(0)| / |l_W(0)| over the steps (relative).
    norm_defect : float
        Largest per-step | |L_B| - l | / l before the projection (relative).
    steps, rejected_steps : int
        Accepted and rejected integration steps.
    rhs_evaluations : int
        Right-hand side evaluations, those for the samples included.
    closed_form_intervals : int
        Stages without moves solved in closed form.
    error_estimate : ErrorEstimate or None
        The global error of the final state, where simulate was asked for it (estimate_error,
        accuracy); steps and evaluations above are those of the reported solve alone.
    """

    momentum_drift: float
    norm_defect: float
    steps: int
    rejected_steps: int
    rhs_evaluations: int
    closed_form_intervals: int
    error_estimate: Optional[ErrorEstimate] = None


@_frozen
class Samples:
    """N evenly spaced samples of the flight, take-off and entry included (N = 0: none).

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times, s.
    L : ndarray, shape (N, 3)
        L_B, the angular momentum about the CoM in the body frame B, kg m^2/s.
    q : ndarray, shape (N, 4)
        q_WB = (w, x, y, z), world from body, continuous in time (w may change sign).
    somersault, twist : ndarray, shape (N,)
        Unwrapped somersault and twist, turns.
    tilt : ndarray, shape (N,)
        Tilt, degrees.
    """

    t: FloatArray
    L: FloatArray
    q: FloatArray
    somersault: FloatArray
    tilt: FloatArray
    twist: FloatArray


@_frozen
class FinalState:
    """The state at entry (the end of the flight).

    Attributes
    ----------
    time : float
        The flight time, s.
    quaternion : ndarray, shape (4,)
        q_WB = (w, x, y, z), world from body, with w >= 0.
    angular_momentum_body : ndarray, shape (3,)
        L_B, kg m^2/s, in the body frame B.
    somersaults, twists : float
        Turns.
    tilt_deg : float
        Degrees.
    dynamic_phase : float
        (1 / l) int L.Omega dt over the flight, rad.
    """

    time: float
    quaternion: FloatArray
    angular_momentum_body: FloatArray
    somersaults: float
    twists: float
    tilt_deg: float
    dynamic_phase: float


@_frozen
class SimulationResult:
    """What salto.simulate returns: the fields of `salto simulate --json` (docs/results.md).

    Attributes
    ----------
    dive : str
        The dive's name.
    final : FinalState
        The state at entry.
    max_tilt_deg : float
        Largest |tilt| over the steps, degrees.
    intervals : list of Interval
        The stages, in time order.
    diagnostics : Diagnostics
        How the integration went.
    samples : Samples
        The requested samples (empty arrays without them).
    """

    dive: str
    final: FinalState
    max_tilt_deg: float
    intervals: List[Interval]
    diagnostics: Diagnostics
    samples: Samples
    # the library's own result, for salto.phase_split; None where the C++ result is not kept
    _native: Any = dataclasses.field(default=None, repr=False, compare=False)


@_frozen
class FinalStates:
    """What salto.simulate_many(..., final_only=True) returns: the fields of FinalState over N
    dives, entry k belonging to dives[k].

    Attributes
    ----------
    time : ndarray, shape (N,)
        Flight times, s.
    quaternion : ndarray, shape (N, 4)
        q_WB = (w, x, y, z), world from body, w >= 0.
    angular_momentum_body : ndarray, shape (N, 3)
        L_B, kg m^2/s, in the body frame B.
    somersaults, twists : ndarray, shape (N,)
        Turns.
    tilt_deg : ndarray, shape (N,)
        Degrees.
    dynamic_phase : ndarray, shape (N,)
        rad.
    """

    time: FloatArray
    quaternion: FloatArray
    angular_momentum_body: FloatArray
    somersaults: FloatArray
    twists: FloatArray
    tilt_deg: FloatArray
    dynamic_phase: FloatArray


@_frozen
class SegmentFrames:
    """The n segments of a body posed at one instant, in the world frame W relative to the
    whole-body CoM (what salto.segment_frames returns). Fields also read by key, f["com"].

    Attributes
    ----------
    names : list of str
        Segment names, parents first.
    parent : list of int
        Index of each segment's parent, -1 for the root.
    joint : ndarray, shape (n, 3)
        Joint centres (segment origins), m, in W.
    com : ndarray, shape (n, 3)
        Segment centres of mass, m, in W.
    axes : list of ndarray, shape (3, 3)
        Principal axes of each segment's equivalent-inertia ellipsoid in W, as columns.
    radii : list of ndarray, shape (3,)
        The ellipsoids' semi-axes, m.
    """

    names: List[str]
    parent: List[int]
    joint: FloatArray
    com: FloatArray
    axes: List[FloatArray]
    radii: List[FloatArray]

    def __getitem__(self, key: str) -> Any:
        """The field named `key` (the mapping access of earlier versions, f["com"])."""
        if key not in _field_names(type(self)):
            raise KeyError(key)
        return getattr(self, key)


# ----------------------------------------------------------------------------------------------
# bodies


@_frozen
class SegmentSummary:
    """One segment of a BodySummary.

    Attributes
    ----------
    name : str
        The segment's name.
    parent : str or None
        Its parent's name, None for the root.
    mass : float
        kg.
    com : list of float
        Its centre of mass in B, m (3 numbers).
    principal_moments : list of float
        Its principal moments about its CoM, kg m^2, ascending.
    """

    name: str
    parent: Optional[str]
    mass: float
    com: List[float]
    principal_moments: List[float]


@_frozen
class BodySummary:
    """What salto.body returns: the body at one instant, as `salto body --json`
    (docs/results.md). Vectors are lists of numbers, in the body frame B.

    Attributes
    ----------
    schema : str
        "salto.body/1".
    time : float
        The instant of the dive, s.
    frame : str
        "B": the frame of every vector.
    coordinates : dict of str to float
        Every coordinate's angle at that instant, rad.
    mass : float
        kg.
    com : list of float
        The whole-body CoM in B, m.
    inertia : list of list of float
        3 x 3 inertia about the CoM, kg m^2, in B.
    principal_moments : list of float
        Ascending, kg m^2.
    principal_axes : list of list of float
        One unit vector (in B) per principal moment.
    segments : list of SegmentSummary
        The segments, parents first.
    notes : list of str
        What loading noticed (also issued as UserWarnings).
    """

    schema: str
    time: float
    frame: str
    coordinates: Dict[str, float]
    mass: float
    com: List[float]
    inertia: List[List[float]]
    principal_moments: List[float]
    principal_axes: List[List[float]]
    segments: List[SegmentSummary]
    notes: List[str]


# ----------------------------------------------------------------------------------------------
# theory


@_frozen
class EulerTopOrbit:
    """A rigid Euler top's orbit in closed form, as `salto top --json` (docs/theory.md).

    Attributes
    ----------
    energy : float
        L.I^-1 L / 2, J.
    period : float
        Period of L_B, s (inf on the separatrix and at rest).
    solid_angle : float
        Signed solid angle of the orbit relative to the equator, sr.
    rotation : float
        Rotation about l per period, rad: Montgomery's 2 E T / l - S, unwrapped.
    rotation_number : float
        rotation / (2 pi).
    family : str
        "around_smallest", "around_largest", "separatrix", "spherical" or "at_rest".
    axis : int
        The body axis the orbit encircles, 0, 1, 2 for x, y, z; -1 none.
    steady : bool
        L_B lies along a principal axis (a fixed point).
    momentum : float
        l = |L|, kg m^2/s.
    cap_solid_angle : float
        Solid angle of the cap the orbit bounds round its axis, sr.
    m : float
        The elliptic parameter of the solution.
    h : float
        The distance from the separatrix.
    """

    energy: float
    period: float
    solid_angle: float
    rotation: float
    rotation_number: float
    family: str
    axis: int
    steady: bool
    momentum: float
    cap_solid_angle: float
    m: float
    h: float


@_frozen
class IntervalPhase:
    """The phases of one stage of a simulated dive (theory/phase_split.hpp). rad, J, s.

    Attributes
    ----------
    start, end, duration : float
        s.
    moving : list of str
        The coordinates that change during the stage.
    mean_energy : float
        J.
    dynamic_phase : float
        (1 / l) int L.Omega dt, rad.
    geometric_phase : float
        int sin(tilt) d(twist), rad.
    geometric_phase_error : float
        Estimated quadrature error of geometric_phase, rad.
    somersault_change, twist_change : float
        Simulated changes over the stage, rad.
    residual : float
        dynamic + geometric - somersault_change, rad.
    nodes : int
        Quadrature nodes used.
    """

    start: float
    end: float
    duration: float
    moving: List[str]
    mean_energy: float
    dynamic_phase: float
    geometric_phase: float
    geometric_phase_error: float
    somersault_change: float
    twist_change: float
    residual: float
    nodes: int


@_frozen
class FiveStageSplit:
    """The Theorem and the master formula term by term, for a dive with the paper's five
    stages (theory/phase_split.hpp, docs/theory-phase.md). rad, J, s, sr, kg m^2.

    Attributes
    ----------
    first_interval, last_interval : ndarray of int, shape (5,)
        The intervals that make up each stage.
    tau, mean_energy, dynamic_phase, geometric_phase : ndarray, shape (5,)
        Per stage: duration (s), mean energy (J), phases (rad).
    somersault_energy : float
        E_s, J.
    twist_energy, twist_energy_closed_form : float
        E_t, simulated and in closed form, J.
    twist_inertia : ndarray, shape (3, 3)
        Inertia of the twisting shape, kg m^2, in B.
    principal_moments : ndarray, shape (3,)
        Its principal moments, kg m^2.
    principal_axes : ndarray, shape (3, 3)
        Its principal axes in B, as columns.
    twist_start_L_B : ndarray, shape (3,)
        L_B at the start of stage 3, kg m^2/s.
    orbit : EulerTopOrbit
        The stage-3 Euler top.
    twisting : bool
        The stage-3 orbit circles the twist axis.
    principal_tilt : float
        rad.
    twist_period : float
        T_t, s.
    solid_angle : float
        S, sr.
    twist_periods : float
        tau3 / T_t.
    twists : int
        n, the number of twists.
    twisting_geometric_phase : float
        -n S, rad.
    correction_solid_angle : float
        S_-, sr.
    kick_phase, shape_change_phase : float
        rad.
    theorem_somersault, master_rhs, master_somersault : float
        rad.
    """

    first_interval: IntArray
    last_interval: IntArray
    tau: FloatArray
    mean_energy: FloatArray
    dynamic_phase: FloatArray
    geometric_phase: FloatArray
    somersault_energy: float
    twist_energy: float
    twist_energy_closed_form: float
    twist_inertia: FloatArray
    principal_moments: FloatArray
    principal_axes: FloatArray
    twist_start_L_B: FloatArray
    orbit: EulerTopOrbit
    twisting: bool
    principal_tilt: float
    twist_period: float
    solid_angle: float
    twist_periods: float
    twists: int
    twisting_geometric_phase: float
    correction_solid_angle: float
    kick_phase: float
    shape_change_phase: float
    theorem_somersault: float
    master_rhs: float
    master_somersault: float


@_frozen
class PhaseSplit:
    """What salto.phase_split returns: the somersault split into its dynamic and geometric
    phases (Cabrera's formula). rad, J, s.

    Attributes
    ----------
    l : float
        |L|, kg m^2/s.
    intervals : list of IntervalPhase
        Per interval.
    duration : float
        s.
    dynamic_phase, geometric_phase, geometric_phase_error : float
        Over the flight, rad.
    somersault_change, twist_change : float
        Simulated, rad.
    residual : float
        dynamic + geometric - simulated, rad.
    samples : int
        Samples of the trajectory used.
    five_stage : bool
        The dive has the paper's five stages.
    structure_note : str
        Why not, when it has not.
    stages : FiveStageSplit or None
        The Theorem and the master formula; None unless five_stage.
    table : str
        The text of `salto report` without the name line.
    """

    l: float
    intervals: List[IntervalPhase]
    duration: float
    dynamic_phase: float
    geometric_phase: float
    geometric_phase_error: float
    somersault_change: float
    twist_change: float
    residual: float
    samples: int
    five_stage: bool
    structure_note: str
    stages: Optional[FiveStageSplit]
    table: str


# ----------------------------------------------------------------------------------------------
# designer


@_frozen
class DesignTarget:
    """The request of salto.design.

    Attributes
    ----------
    somersaults : float
        m, turns.
    twists : int
        n, whole twists.
    flight_time : float
        T_air, s.
    plus_half_twist : bool
        Half a twist more than `twists`.
    direction : str
        "forward" or "backward".
    """

    somersaults: float
    twists: int
    flight_time: float
    plus_half_twist: bool
    direction: str


@_frozen
class Timings:
    """Stage durations, s: 1 pure somersault, 2 the move, 3 twisting, 4 the move back, 5 pure
    somersault.

    Attributes
    ----------
    tau1, tau2, tau3, tau4, tau5 : float
        s.
    flight_time : float
        Their sum, s.
    """

    tau1: float
    tau2: float
    tau3: float
    tau4: float
    tau5: float
    flight_time: float


@_frozen
class KickEstimate:
    """The designer's kick-model estimate for l = 1 (energies scale as l^2, times as 1/l).

    Attributes
    ----------
    tilt : float
        The kick's tilt of L_B, rad.
    somersault_inertia : float
        kg m^2.
    e_s, e_t : float
        E_s / l^2 and E_t / l^2, 1/(kg m^2).
    period : float
        l T_t, kg m^2.
    solid_angle : float
        sr.
    rotation : float
        rad per twist.
    twisting : bool
        The stage-3 orbit circles the twist axis.
    twisting_shape_inertia : float
        I_yy of the twisting shape, kg m^2 (above somersault_inertia when a pike opens).
    """

    tilt: float
    somersault_inertia: float
    e_s: float
    e_t: float
    period: float
    solid_angle: float
    rotation: float
    twisting: bool
    twisting_shape_inertia: float


@_frozen
class MasterFormulaTerms:
    """The terms of the master formula of a designed dive.

    Attributes
    ----------
    E_s, E2_mean, E_t, E4_mean : float
        Energies of stages 1 and 5, 2, 3, 4, J.
    S, S_minus : float
        Solid angles, sr.
    dynamic : float
        The dynamic phase, rad.
    """

    E_s: float
    E2_mean: float
    E_t: float
    E4_mean: float
    S: float
    S_minus: float
    dynamic: float


@_frozen
class DesignResult:
    """What salto.design returns (docs/design.md).

    Attributes
    ----------
    target : DesignTarget
        The request.
    l : float
        The take-off momentum, kg m^2/s: L_B(0) = (0, l, 0).
    timings : Timings
        tau1 .. tau5, s.
    return_adjusted : bool
        tau4 was solved for.
    kick : KickEstimate
        The kick model's estimate for l = 1.
    kick_l : float
        The kick model's l (the starting guess), kg m^2/s.
    terms : MasterFormulaTerms
        The master formula.
    check : SimulationResult
        The designed dive simulated as salto.simulate does.
    somersault_error, twist_error, off_axis : float
        Of the check, rad.
    simulations : int
        Simulator runs used.
    dive : Dive
        The designed dive; salto.expand(dive) is the file `salto design` writes.
    """

    target: DesignTarget
    l: float
    timings: Timings
    return_adjusted: bool
    kick: KickEstimate
    kick_l: float
    terms: MasterFormulaTerms
    check: SimulationResult
    somersault_error: float
    twist_error: float
    off_axis: float
    simulations: int
    dive: Dive


@_frozen
class ScanRows:
    """The points of a scan as columns, n-major then increasing l.

    Attributes
    ----------
    twists : ndarray of int32
        n in whole twists (half_twists // 2).
    half_twists : ndarray of int32
        n in half twists (2 n): odd in the rows of a scan with half_twists.
    l : ndarray
        kg m^2/s.
    flight_time : ndarray
        T_air, s.
    pure_somersault : ndarray
        tau1 + tau5, s.
    tau3, tau4 : ndarray
        s; NaN where undefined.
    feasible : ndarray of bool
        The dive exists at this point.
    """

    twists: IntArray
    half_twists: IntArray
    l: FloatArray
    flight_time: FloatArray
    pure_somersault: FloatArray
    tau3: FloatArray
    tau4: FloatArray
    feasible: BoolArray


@_frozen
class TwistLimit:
    """Per number of twists n: where the curve ends and which momenta fit the flight range.

    Attributes
    ----------
    twists : int
        n in whole twists (half_twists // 2).
    half_twists : int
        n in half twists (2 n).
    reachable : bool
        Some l gives the somersaults with n twists.
    min_somersaults : float
        The kick-model lower bound, turns (0 for n = 0).
    l_max : float
        Momentum of the shortest flight, kg m^2/s (NaN if none).
    limit : str
        What ends the curve: "pure_twisting", "twists_stop_fitting" or "solver_limit".
    min_flight_time : float
        That shortest flight, s (NaN if not reachable).
    fits_range : bool
        min_flight_time <= flight_max.
    l_low, l_high : float
        Momenta for flight_max and for max(flight_min, min_flight_time), kg m^2/s.
    reason : str
        Why not reachable or not fitting, in numbers.
    """

    twists: int
    half_twists: int
    reachable: bool
    min_somersaults: float
    l_max: float
    limit: str
    min_flight_time: float
    fits_range: bool
    l_low: float
    l_high: float
    reason: str


@_frozen
class ScanOptions:
    """The ranges a scan ran over.

    Attributes
    ----------
    somersaults : float
        m, turns.
    max_twists : int
        N: rows for n = 0 .. N.
    half_twists : bool
        Rows every half twist (asked for, or a code with an odd number of half twists).
    direction : str
        "forward" or "backward" (L_B(0) = (0, -l, 0)).
    l_min, l_max, l_step : float
        kg m^2/s.
    flight_min, flight_max : float
        s.
    """

    somersaults: float
    max_twists: int
    half_twists: bool
    direction: str
    l_min: float
    l_max: float
    l_step: float
    flight_min: float
    flight_max: float


@_frozen
class ScanResult:
    """What salto.scan returns.

    Attributes
    ----------
    rows : ScanRows
        The points.
    limits : list of TwistLimit
        Per n = 0 .. max_twists (every half twist with half_twists).
    max_feasible_twists : int
        The largest whole n whose shortest flight fits [flight_min, flight_max]; -1 none.
    max_feasible_half_twists : int
        The largest n in half twists (2 n) that fits, among the rows scanned; -1 none.
    options : ScanOptions
        The ranges.
    """

    rows: ScanRows
    limits: List[TwistLimit]
    max_feasible_twists: int
    max_feasible_half_twists: int
    options: ScanOptions
    # the library's own result, for salto.scan_csv
    _native: Any = dataclasses.field(default=None, repr=False, compare=False)


@_frozen
class OptimiseParameter:
    """One free parameter of salto.optimise at the optimum.

    Attributes
    ----------
    name : str
        "right_shoulder_abduction.to", "shoulder_abduction.from" (a left-right pair's shared
        start), "move_time" or "split"; with move_timing="each" also "COORD.duration" and
        "COORD.at" (a move's start relative to the first free coordinate's).
    value, lo, hi : float
        The value and its range: rad for angles, s for times, a share for split.
    unit : str
        "rad", "s" or "share".
    """

    name: str
    value: float
    lo: float
    hi: float
    unit: str


@_frozen
class OptimiseHistory:
    """Every evaluation of salto.optimise, in a fixed order (the same for every thread count).

    Attributes
    ----------
    stage : list of str
        "kick" (somersaults per twist of the kick model), "min_flight" (the shortest flight for
        n twists, s) or "design" (the objective at the flight time).
    twists : numpy.ndarray of int
        n the evaluation was at (0 for "kick").
    local : numpy.ndarray of bool
        In a local run (else the global stage).
    run : numpy.ndarray of int
        The local run, -1 for the global stage.
    feasible : numpy.ndarray of bool
        The designer made the dive.
    objective, best : numpy.ndarray
        The objective (NaN where infeasible) and the best so far in its stage and n.
    x : numpy.ndarray
        Parameters, one row per evaluation (the units of OptimiseParameter; NaN-padded where a
        stage had fewer).
    """

    stage: List[str]
    twists: IntArray
    local: BoolArray
    run: IntArray
    feasible: BoolArray
    objective: FloatArray
    best: FloatArray
    x: FloatArray


@_frozen
class TwistsTried:
    """For objective "twists": the best found at one n.

    Attributes
    ----------
    twists : int
        n.
    min_flight : float
        The shortest flight found for n twists, s (NaN if none).
    lands : bool
        It fits the flight time.
    designed : bool
        A technique that lands n twists was designed at the flight time (when none could be,
        the search goes on to n - 1).
    """

    twists: int
    min_flight: float
    lands: bool
    designed: bool


@_frozen
class EntryErrorSummary:
    """The Monte Carlo of timing errors at the optimum (robust objectives).

    Attributes
    ----------
    mean, rms, max : float
        Of the entry error, rad: the angle from the designed to the perturbed final orientation.
    samples : int
        Perturbed dives.
    """

    mean: float
    rms: float
    max: float
    samples: int


@_frozen
class OptimiseResult:
    """What salto.optimise returns (docs/optimise.md).

    Attributes
    ----------
    objective : str
        "twists", "tilt", "momentum", "effort" or "entry_error".
    value : float
        The objective at the optimum: for "twists" the shortest flight of the best technique for
        the most twists (s) or, with robust, the mean entry error (rad); tilt rad, momentum
        kg m^2/s, effort rad^2/s, entry_error rad.
    twists : int
        n of the designed dive.
    somersaults, flight_time : float
        m (turns) and T_air (s).
    l : float
        The take-off momentum, kg m^2/s.
    timings : Timings
        tau1 .. tau5, s.
    split : float
        Share of the pure somersault before the twist.
    evaluations : int
        Objective evaluations in all.
    parameters : list of OptimiseParameter
        At the optimum.
    technique : list of (str, float, float)
        The best technique: (coordinate, from, to), rad (with move_timing="each" each move's
        start and duration are in parameters).
    move_time : float
        Its move time, s (with move_timing="each", that of coordinates that are not free).
    history : OptimiseHistory
        Every evaluation.
    twists_tried : list of TwistsTried
        For "twists": the n tried, from the kick model's bound down.
    entry_error : EntryErrorSummary or None
        With a robust objective.
    check : SimulationResult
        The dive simulated as salto.simulate does.
    somersault_error, twist_error, off_axis : float
        Of the check, rad.
    dive : Dive
        The optimised dive; salto.expand(dive) is the file `salto optimise` writes.
    """

    objective: str
    value: float
    twists: int
    somersaults: float
    flight_time: float
    l: float
    timings: Timings
    split: float
    evaluations: int
    parameters: List[OptimiseParameter]
    technique: List[Tuple[str, float, float]]
    move_time: float
    history: OptimiseHistory
    twists_tried: List[TwistsTried]
    entry_error: Optional[EntryErrorSummary]
    check: SimulationResult
    somersault_error: float
    twist_error: float
    off_axis: float
    dive: Dive


# ----------------------------------------------------------------------------------------------
# building the classes from the C++ module's dictionaries

RESULT_CLASSES = (
    BodyAngles, Interval, ErrorEstimate, Diagnostics, Samples, FinalState, SimulationResult, FinalStates,
    SegmentFrames, SegmentSummary, BodySummary, EulerTopOrbit, IntervalPhase, FiveStageSplit,
    PhaseSplit, DesignTarget, Timings, KickEstimate, MasterFormulaTerms, DesignResult, ScanRows,
    TwistLimit, ScanOptions, ScanResult, OptimiseParameter, OptimiseHistory, TwistsTried,
    EntryErrorSummary, OptimiseResult,
)

T = TypeVar("T")
_converters: Dict[type, Dict[str, Optional[Callable[[Any], Any]]]] = {}


def _field_names(cls: type) -> Dict[str, None]:
    return dict.fromkeys(f.name for f in dataclasses.fields(cls))


def _converter(hint: Any) -> Optional[Callable[[Any], Any]]:
    """How a value of the C++ dictionaries becomes a field of type `hint`: a nested result
    class from its dict, a list of them from a list, None kept where the hint is Optional;
    None for values taken as they are."""
    if dataclasses.is_dataclass(hint):
        return lambda v: build(hint, v)
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin is list and args and dataclasses.is_dataclass(args[0]):
        item = args[0]
        return lambda v: [build(item, x) for x in v]
    if origin is typing.Union and type(None) in args:
        inner = _converter(next(a for a in args if a is not type(None)))
        if inner is not None:
            return lambda v: None if v is None else inner(v)
    return None


def build(cls: Type[T], d: Dict[str, Any], **extra: Any) -> T:
    """A result class from a dict with exactly its fields (TypeError otherwise: the C++ module
    and the class disagree), nested dicts and lists of dicts becoming the fields' classes.
    `extra` sets fields that do not come from the dict (_native)."""
    table = _converters.get(cls)
    if table is None:
        hints = typing.get_type_hints(cls)
        table = {f.name: _converter(hints[f.name]) for f in dataclasses.fields(cls)}
        _converters[cls] = table
    kwargs = {}
    for key, value in d.items():
        if key not in table:
            raise TypeError(f"{cls.__name__} has no field '{key}'")
        convert = table[key]
        kwargs[key] = value if convert is None else convert(value)
    return cls(**kwargs, **extra)
