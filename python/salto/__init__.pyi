# Type stub of the package salto (PEP 561; py.typed beside it): every public name of
# salto/__init__.py, the C++ classes and functions of salto._salto and the result classes of
# salto/_results.py. Units as in docs/python.md: L_B in kg m^2/s in the body frame B, q_WB
# world-from-body (w, x, y, z), angles in rad unless named _deg, times in s. The defaults are
# the C++ options' (python/tests/test_typing.py holds them to the module's).
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from os import PathLike
from typing import Any, Literal, overload

import numpy as np
import numpy.typing as npt

_FloatArray = npt.NDArray[np.float64]
_IntArray = npt.NDArray[np.int32]
_BoolArray = npt.NDArray[np.bool_]
_Path = str | PathLike[str]
_DiveOrPath = Dive | _Path
_Body = Literal["one_arm_diver", "human"] | Dive | _Path
_Integrator = Literal["rkf78", "cash_karp54", "dopri5", "bulirsch_stoer"]
_Profile = Literal["cosine", "quintic", "linear"]
_ReturnTiming = Literal["auto", "mirror", "adjust"]
_Move = str | tuple[str, float, float]
_Moves = _Move | Sequence[_Move] | None
_ActionMove = tuple[str, float, float, float] | str
_Actions = _ActionMove | Sequence[_ActionMove] | None
_Progress = bool | Callable[[int, int], object] | None
_Shape = Mapping[str, float] | Sequence[float] | None

__version__: str
PRESETS: tuple[str, str]
MAX_STEPS: int

# ----------------------------------------------------------------------------------------------
# errors

class DiveFileError(ValueError):
    file: str
    line: int
    key: str
    problem: str

class SimulationError(RuntimeError): ...

class BatchError(SimulationError):
    index: int

class DesignError(ValueError):
    kind: Literal["bad_request", "not_steady", "no_twist", "unreachable", "flight_too_short",
                  "asymmetric", "no_convergence"]

# ----------------------------------------------------------------------------------------------
# the C++ classes

class Dive:
    @property
    def name(self) -> str: ...
    @property
    def duration(self) -> float: ...
    @property
    def angular_momentum(self) -> _FloatArray: ...
    @property
    def segments(self) -> list[str]: ...
    @property
    def coordinates(self) -> list[str]: ...
    def shape(self, t: float) -> dict[str, float]: ...
    def to_dict(self) -> dict[str, Any]: ...
    def with_move_times(self, times: Mapping[str, Sequence[tuple[float, float]]]) -> Dive: ...

class KickModel:
    @property
    def coordinates(self) -> list[str]: ...
    @property
    def before(self) -> _FloatArray: ...
    @property
    def after(self) -> _FloatArray: ...
    @property
    def l(self) -> float: ...
    @property
    def I_s(self) -> _FloatArray: ...
    @property
    def I_t(self) -> _FloatArray: ...
    @property
    def L_s(self) -> _FloatArray: ...
    @property
    def L_t(self) -> _FloatArray: ...
    @property
    def R(self) -> _FloatArray: ...
    @property
    def phase_vector(self) -> _FloatArray: ...
    @property
    def kick_phase(self) -> float: ...
    @property
    def planar(self) -> bool: ...
    @property
    def chi(self) -> float: ...
    @property
    def planar_tilt(self) -> float: ...
    @property
    def P(self) -> _FloatArray: ...
    @property
    def psi(self) -> float: ...
    @property
    def J(self) -> _FloatArray: ...
    @property
    def L_J(self) -> _FloatArray: ...
    @property
    def steady_start(self) -> bool: ...
    @property
    def E_s(self) -> float: ...
    @property
    def E_t(self) -> float: ...
    @property
    def orbit(self) -> EulerTopOrbit: ...
    @property
    def T_t(self) -> float: ...
    @property
    def S(self) -> float: ...
    @property
    def rotation(self) -> float: ...
    @property
    def twisting(self) -> bool: ...
    def dynamic_phase(self, L_before: npt.ArrayLike) -> float: ...
    def somersault_angle(self, tau1_plus_tau5: float, twists: int) -> float: ...
    def pure_twisting_somersaults(self, twists: int) -> float: ...
    def pure_twisting_twists(self, somersaults: float) -> float: ...
    def flight_time(self, somersaults: float, twists: int) -> float: ...
    def somersaults(self, flight_time: float, twists: int) -> float: ...
    def twists(self, flight_time: float, somersaults: float) -> float: ...

# ----------------------------------------------------------------------------------------------
# the result classes (salto/_results.py)

@dataclass(frozen=True)
class BodyAngles:
    somersaults: float
    twists: float
    tilt_deg: float

@dataclass(frozen=True)
class Interval:
    start: float
    end: float
    moving: list[str]
    mean_energy: float
    dynamic_phase: float
    angles_start: BodyAngles
    angles_end: BodyAngles

@dataclass(frozen=True)
class ErrorEstimate:
    orientation: float
    momentum: float
    somersaults: float
    twists: float
    tilt_deg: float
    rtol: float
    reference_rtol: float
    solves: int

@dataclass(frozen=True)
class Diagnostics:
    momentum_drift: float
    norm_defect: float
    steps: int
    rejected_steps: int
    rhs_evaluations: int
    closed_form_intervals: int
    error_estimate: ErrorEstimate | None = None

@dataclass(frozen=True)
class Samples:
    t: _FloatArray
    L: _FloatArray
    q: _FloatArray
    somersault: _FloatArray
    tilt: _FloatArray
    twist: _FloatArray

@dataclass(frozen=True)
class FinalState:
    time: float
    quaternion: _FloatArray
    angular_momentum_body: _FloatArray
    somersaults: float
    twists: float
    tilt_deg: float
    dynamic_phase: float

@dataclass(frozen=True)
class SimulationResult:
    dive: str
    final: FinalState
    max_tilt_deg: float
    intervals: list[Interval]
    diagnostics: Diagnostics
    samples: Samples

@dataclass(frozen=True)
class FinalStates:
    time: _FloatArray
    quaternion: _FloatArray
    angular_momentum_body: _FloatArray
    somersaults: _FloatArray
    twists: _FloatArray
    tilt_deg: _FloatArray
    dynamic_phase: _FloatArray

@dataclass(frozen=True)
class SegmentFrames:
    names: list[str]
    parent: list[int]
    joint: _FloatArray
    com: _FloatArray
    axes: list[_FloatArray]
    radii: list[_FloatArray]
    def __getitem__(self, key: str) -> Any: ...

@dataclass(frozen=True)
class SegmentSummary:
    name: str
    parent: str | None
    mass: float
    com: list[float]
    principal_moments: list[float]

@dataclass(frozen=True)
class BodySummary:
    schema: str
    time: float
    frame: str
    coordinates: dict[str, float]
    mass: float
    com: list[float]
    inertia: list[list[float]]
    principal_moments: list[float]
    principal_axes: list[list[float]]
    segments: list[SegmentSummary]
    notes: list[str]

@dataclass(frozen=True)
class EulerTopOrbit:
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

@dataclass(frozen=True)
class IntervalPhase:
    start: float
    end: float
    duration: float
    moving: list[str]
    mean_energy: float
    dynamic_phase: float
    geometric_phase: float
    geometric_phase_error: float
    somersault_change: float
    twist_change: float
    residual: float
    nodes: int

@dataclass(frozen=True)
class FiveStageSplit:
    first_interval: _IntArray
    last_interval: _IntArray
    tau: _FloatArray
    mean_energy: _FloatArray
    dynamic_phase: _FloatArray
    geometric_phase: _FloatArray
    somersault_energy: float
    twist_energy: float
    twist_energy_closed_form: float
    twist_inertia: _FloatArray
    principal_moments: _FloatArray
    principal_axes: _FloatArray
    twist_start_L_B: _FloatArray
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

@dataclass(frozen=True)
class PhaseSplit:
    l: float
    intervals: list[IntervalPhase]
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
    stages: FiveStageSplit | None
    table: str

@dataclass(frozen=True)
class DesignTarget:
    somersaults: float
    twists: int
    flight_time: float
    plus_half_twist: bool
    direction: str

@dataclass(frozen=True)
class Timings:
    tau1: float
    tau2: float
    tau3: float
    tau4: float
    tau5: float
    flight_time: float

@dataclass(frozen=True)
class KickEstimate:
    tilt: float
    somersault_inertia: float
    e_s: float
    e_t: float
    period: float
    solid_angle: float
    rotation: float
    twisting: bool
    twisting_shape_inertia: float

@dataclass(frozen=True)
class MasterFormulaTerms:
    E_s: float
    E2_mean: float
    E_t: float
    E4_mean: float
    S: float
    S_minus: float
    dynamic: float

@dataclass(frozen=True)
class DesignResult:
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

@dataclass(frozen=True)
class ScanRows:
    twists: _IntArray
    half_twists: _IntArray
    l: _FloatArray
    flight_time: _FloatArray
    pure_somersault: _FloatArray
    tau3: _FloatArray
    tau4: _FloatArray
    feasible: _BoolArray

@dataclass(frozen=True)
class TwistLimit:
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

@dataclass(frozen=True)
class ScanOptions:
    somersaults: float
    max_twists: int
    half_twists: bool
    direction: str
    l_min: float
    l_max: float
    l_step: float
    flight_min: float
    flight_max: float

@dataclass(frozen=True)
class ScanResult:
    rows: ScanRows
    limits: list[TwistLimit]
    max_feasible_twists: int
    max_feasible_half_twists: int
    options: ScanOptions

@dataclass(frozen=True)
class OptimiseParameter:
    name: str
    value: float
    lo: float
    hi: float
    unit: str

@dataclass(frozen=True)
class OptimiseHistory:
    stage: list[str]
    twists: _IntArray
    local: _BoolArray
    run: _IntArray
    feasible: _BoolArray
    objective: _FloatArray
    best: _FloatArray
    x: _FloatArray

@dataclass(frozen=True)
class TwistsTried:
    twists: int
    min_flight: float
    lands: bool
    designed: bool

@dataclass(frozen=True)
class EntryErrorSummary:
    mean: float
    rms: float
    max: float
    samples: int

@dataclass(frozen=True)
class OptimiseResult:
    objective: str
    value: float
    twists: int
    somersaults: float
    flight_time: float
    l: float
    timings: Timings
    split: float
    evaluations: int
    parameters: list[OptimiseParameter]
    technique: list[tuple[str, float, float]]
    move_time: float
    history: OptimiseHistory
    twists_tried: list[TwistsTried]
    entry_error: EntryErrorSummary | None
    check: SimulationResult
    somersault_error: float
    twist_error: float
    off_axis: float
    dive: Dive

# ----------------------------------------------------------------------------------------------
# dives

def load(path: str) -> Dive: ...
def parse(text: str, name: str = "<string>", folder: str = ".") -> Dive: ...
def expand(dive: Dive) -> str: ...
def dive_from_dict(d: Mapping[str, Any], name: str = "<dict>", folder: str = ".") -> Dive: ...
def load_body(path: _Path) -> Dive: ...
def body(source: _DiveOrPath, at: float = 0.0) -> BodySummary: ...
def export_biomod(source: _DiveOrPath, path: _Path) -> None: ...
def segment_frames(dive: Dive, t: float, q_WB: npt.ArrayLike) -> SegmentFrames: ...

# ----------------------------------------------------------------------------------------------
# simulation

def simulate(dive: _DiveOrPath, samples: int = 0, rtol: float = 1e-11,
             integrator: _Integrator = "rkf78", max_steps: int = 20000000,
             integrate_rigid: bool = False, estimate_error: bool = False,
             accuracy: float = 0.0) -> SimulationResult: ...
@overload
def simulate_many(dives: Iterable[_DiveOrPath], samples: int = 0, rtol: float = 1e-11,
                  integrator: _Integrator = "rkf78", max_steps: int = 20000000, threads: int = 0,
                  progress: _Progress = None, final_only: Literal[False] = False,
                  integrate_rigid: bool = False) -> list[SimulationResult]: ...
@overload
def simulate_many(dives: Iterable[_DiveOrPath], samples: int = 0, rtol: float = 1e-11,
                  integrator: _Integrator = "rkf78", max_steps: int = 20000000, threads: int = 0,
                  progress: _Progress = None, *, final_only: Literal[True],
                  integrate_rigid: bool = False) -> FinalStates: ...

# ----------------------------------------------------------------------------------------------
# theory

def top(inertia: npt.ArrayLike, momentum: npt.ArrayLike) -> EulerTopOrbit: ...
def kick(body: _Body = "one_arm_diver", moves: _Moves = None,
         momentum: npt.ArrayLike | None = None, before: _Shape = None,
         after: _Shape = None) -> KickModel: ...
def phase_split(dive: _DiveOrPath, result: SimulationResult | None = None, samples: int = 2000,
                rtol: float = 1e-12, stencil_points: int = 8) -> PhaseSplit: ...
def report(dive: _DiveOrPath, samples: int = 2000, rtol: float = 1e-12) -> str: ...

# ----------------------------------------------------------------------------------------------
# designer

def design(body: _Body = "one_arm_diver", somersaults: float = 1.5, twists: int = 1,
           flight_time: float = 1.7, move_time: float = 0.25, moves: _Moves = None,
           profile: _Profile = "cosine", return_timing: _ReturnTiming = "auto",
           split: float | None = None, name: str | None = None, start: _Actions = None,
           stop: _Actions = None, contact_tilt: float = 0.0,
           direction: Literal["forward", "backward"] = "forward", plus_half_twist: bool = False,
           code: str | None = None, joint_ranges: bool = True) -> DesignResult: ...
def scan(body: _Body = "one_arm_diver", somersaults: float = 1.5, max_twists: int = 4,
         l_min: float = 40.0, l_max: float = 160.0, l_step: float = 5.0,
         flight_min: float = 1.5, flight_max: float = 2.0, move_time: float = 0.25,
         moves: _Moves = None, profile: _Profile = "cosine",
         return_timing: _ReturnTiming = "auto", split: float = 0.0, threads: int = 0,
         progress: _Progress = None, code: str | None = None,
         direction: Literal["forward", "back"] | None = None, half_twists: bool = False,
         joint_ranges: bool = True, start: _Actions = None,
         stop: _Actions = None) -> ScanResult: ...
def scan_csv(result: ScanResult) -> str: ...
def optimise(body: _Body = "one_arm_diver", somersaults: float = 1.5, twists: int | None = None,
             flight_time: float = 1.7, maximise: Literal["twists"] | None = None,
             minimise: Literal["tilt", "momentum", "effort"] | None = None,
             free: str | Sequence[str] = (),
             bounds: Mapping[str, tuple[float, float]] | None = None,
             robust: float | None = None, samples: int = 32, min_move_time: float = 0.2,
             max_move_time: float = 0.5, global_points: int = 0, local_starts: int = 2,
             local_evaluations: int = 80, seed: int = 1, backward: bool = False,
             threads: int = 0, progress: _Progress = None,
             move_timing: Literal["shared", "each"] = "shared", code: str | None = None,
             direction: Literal["forward", "back"] | None = None) -> OptimiseResult: ...
