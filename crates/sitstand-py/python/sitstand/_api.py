"""sitstand's calls, one per command of the command line."""

from __future__ import annotations

import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import pandas as pd

from . import _native
from ._native import ArgumentError, Scenario
from ._progress import callback
from ._results import (
    Advice,
    Analysis,
    MotionAdvice,
    Movement,
    Muscles,
    Sensitivity,
    SensitivityShard,
    Study,
    Sweep,
    SweepShard,
)

Progress = Any  # a callable (done, total) or a tqdm bar


def reproduce(scenario: Optional[Scenario] = None, progress: Progress = None) -> Study:
    """The paper's whole study for ``scenario`` (default: the paper's), as ``sitstand
    reproduce`` runs it: the seat-off grid and its filters, every adopted movement under every
    configured objective, the paper's quantities and the comparison with its numbers.

    Runs without the GIL; Ctrl-C cancels it (``KeyboardInterrupt``); ``progress`` (a callable
    ``(done, total)`` or a ``tqdm`` bar) counts movements, prepared then solved."""
    return Study(_native.reproduce(scenario, callback(progress)))


def _objectives(objective: Union[str, Sequence[str]]) -> List[str]:
    return [objective] if isinstance(objective, str) else list(objective)


def movement_results(
    hip_x_cm: float,
    trunk_deg: float,
    objective: Union[str, Sequence[str]] = "activation_squared",
    scenario: Optional[Scenario] = None,
) -> Movement:
    """One movement in full (``sitstand movement``): from the seat-off posture with the hip
    ``hip_x_cm`` behind the ankle (cm, allowed [-100, 200]) and the trunk ``trunk_deg`` forward
    of vertical (deg, allowed [-90, 120]), under ``objective`` (``activation_squared``/``J1``,
    ``stress_squared``/``J2``, or a list of both: solved in one pass)."""
    return Movement(_native.movement(float(hip_x_cm), float(trunk_deg), _objectives(objective), scenario))


def movement(
    hip_x_cm: float,
    trunk_deg: float,
    objective: Union[str, Sequence[str]] = "activation_squared",
    scenario: Optional[Scenario] = None,
) -> pd.DataFrame:
    """The frames of one movement (``frames.csv``; columns: :attr:`Movement.frames`), with
    ``movement.json`` in ``.attrs["movement"]``. See :func:`movement_results` for the
    arguments and for the figures and files."""
    m = movement_results(hip_x_cm, trunk_deg, objective, scenario)
    frames = m.frames
    frames.attrs["movement"] = m.info
    return frames


def _range(trials_range: Optional[Tuple[int, int]]) -> Optional[Tuple[int, int]]:
    if trials_range is None:
        return None
    try:
        start, stop = trials_range
        return int(start), int(stop)
    except (TypeError, ValueError):
        raise ArgumentError(f"trials_range: {trials_range!r} is not (start, stop)") from None


def sensitivity(
    trials: Optional[int] = None,
    seed: Optional[int] = None,
    scenario: Optional[Scenario] = None,
    trials_range: Optional[Tuple[int, int]] = None,
    progress: Progress = None,
) -> Union[Sensitivity, SensitivityShard]:
    """The sensitivity analysis (``sitstand sensitivity``): ``trials`` random parameter sets
    (default: the scenario's, 10 as in the paper) from ``seed`` through the whole study.

    With ``trials_range=(start, stop)``, only those trials (a shard; 0-based, ``stop``
    excluded) of the ``trials``-trial run: a :class:`SensitivityShard` for
    :func:`merge_sensitivity`, which gives exactly the single run. Progress counts trials."""
    out = _native.sensitivity(trials, seed, scenario, _range(trials_range), callback(progress))
    if isinstance(out, _native.SensitivityShardHandle):
        return SensitivityShard(out)
    return Sensitivity(out)


def _shards(parts: Iterable[Any], cls: type, native: Any) -> List[Any]:
    out = []
    for p in parts:
        if isinstance(p, cls):
            out.append(p._h)
        elif isinstance(p, (str, os.PathLike)):
            out.append(native.read(os.fspath(p)))
        else:
            raise ArgumentError(f"shards: {p!r} is not a {cls.__name__} or a path")
    return out


def merge_sensitivity(parts: Iterable[Union[SensitivityShard, str, "os.PathLike[str]"]]) -> Sensitivity:
    """The sensitivity run of its shards (any order; shards, shard files, or directories holding
    ``sensitivity_shard.json``): exactly :func:`sensitivity`'s result for the whole run, files
    byte-identical. Shards of different runs, gaps and overlaps raise ``ArgumentError``."""
    handles = _shards(parts, SensitivityShard, _native.SensitivityShardHandle)
    return Sensitivity(_native.merge_sensitivity(handles))


def _number(v: Any) -> str:
    """A number as the command line's ``--param`` would spell it (and sitstand writes numbers:
    the shortest text that reads back to the value, no ``.0``), so that the sweep's request, and
    with it ``manifest.json``, is the command line's for the same values."""
    x = float(v)
    return str(int(x)) if x.is_integer() and abs(x) < 1e15 else repr(x)


def _parameter(key: str, value: Any) -> str:
    if isinstance(value, str):
        return f"{key}={value}"
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return f"{key}={_number(value)}"
    try:
        start, stop, step = value
    except (TypeError, ValueError):
        raise ArgumentError(
            f"sweep: {key}={value!r}: expected (FROM, TO, STEP), a number or 'FROM:TO:STEP'"
        ) from None
    return f"{key}={_number(start)}:{_number(stop)}:{_number(step)}"


def sweep(
    parameters: Union[Mapping[str, Any], Sequence[str]],
    trials: Optional[int] = None,
    scenario: Optional[Scenario] = None,
    fixed_hip_offset: bool = False,
    trials_range: Optional[Tuple[int, int]] = None,
    progress: Progress = None,
) -> Union[Sweep, SweepShard]:
    """The whole study at each value of one or two configuration values (``sitstand sweep``):
    ``{"chair.seat_height_m": (0.35, 0.55, 0.05)}`` (FROM, TO, STEP, inclusive), a single
    number, ``"FROM:TO:STEP"``, or ``["NAME=FROM:TO:STEP", …]`` as on the command line; two keys
    give a grid (the first outermost). ``trials``: random parameter sets per point, for
    intervals; ``trials_range=(start, stop)`` computes only those (a :class:`SweepShard` for
    :func:`merge_sweep`). ``fixed_hip_offset`` keeps ``chair.hip_above_seat_m`` when
    ``body.height_m`` changes. Progress counts points."""
    if isinstance(parameters, Mapping):
        specs = [_parameter(k, v) for k, v in parameters.items()]
    else:
        specs = [str(p) for p in parameters]
    out = _native.sweep(specs, trials, fixed_hip_offset, scenario, _range(trials_range), callback(progress))
    if isinstance(out, _native.SweepShardHandle):
        return SweepShard(out)
    return Sweep(out)


def merge_sweep(parts: Iterable[Union[SweepShard, str, "os.PathLike[str]"]]) -> Sweep:
    """The sweep of its shards (any order): exactly :func:`sweep`'s result with all its trials."""
    return Sweep(_native.merge_sweep(_shards(parts, SweepShard, _native.SweepShardHandle)))


def advise(
    height_m: Optional[float] = None,
    mass_kg: Optional[float] = None,
    seat_height_m: Optional[float] = None,
    max_hip_flexion_deg: Optional[float] = None,
    movement_duration_s: Optional[float] = None,
    strength: Optional[Mapping[str, float]] = None,
    objective: str = "activation_squared",
    trials: Optional[int] = None,
    fine_step_cm: Optional[float] = None,
    fine_step_deg: Optional[float] = None,
    exhaustive: bool = False,
    fixed_hip_offset: bool = False,
    scenario: Optional[Scenario] = None,
    progress: Progress = None,
) -> Advice:
    """The movement of least hip contact force one person can perform (``sitstand advise``):
    body height (m) and mass (kg), seat height (m), the most hip flexion they reach (deg), the
    movement time from seat-off to standing (s; default the scenario's 1.55), and ``strength``
    scales by group (``{"hip_extensors": 0.6}``; groups: all, hip_extensors, knee_extensors,
    plantarflexors, or one muscle). ``trials``: random parameter sets for the interval of the
    peak force (default: 100, as the command line; 0: none); ``fine_step_cm``/``fine_step_deg``:
    the fine search's steps (default 0.25 cm and 0.25°, or the grid's step when finer; allowed:
    1/10 of the grid's step up to that step). Progress counts the search's stages."""
    return Advice(_native.advise(**_advice_arguments(locals())))


def _advice_arguments(arguments: Dict[str, Any]) -> Dict[str, Any]:
    """The native ``advise``'s keywords from the arguments of :func:`advise` or
    :func:`advise_from_motion` (``motion`` is the native ``from_motion``)."""
    kw = dict(arguments)
    kw["strength"] = [(str(k), float(v)) for k, v in (kw["strength"] or {}).items()]
    kw["progress"] = callback(kw["progress"])
    if "motion" in kw:
        kw["from_motion"] = _path(kw.pop("motion"))
        kw["model"] = _path(kw["model"])
        kw["grf"] = _path(kw["grf"])
        kw["plates"] = _plates(kw["plates"])
    return kw


def _plates(plates: Optional[Mapping[str, str]]) -> List[str]:
    """``{"ground_force_3": "seat"}`` as the native ``PREFIX=ROLE`` strings (``--plate``)."""
    return [f"{k}={v}" for k, v in (plates or {}).items()]


def _path(p: Optional[Union[str, "os.PathLike[str]"]]) -> Optional[str]:
    return None if p is None else os.fspath(p)


def advise_from_motion(
    motion: Union[str, "os.PathLike[str]"],
    model: Optional[Union[str, "os.PathLike[str]"]] = None,
    grf: Optional[Union[str, "os.PathLike[str]"]] = None,
    from_s: Optional[float] = None,
    to_s: Optional[float] = None,
    height_m: Optional[float] = None,
    mass_kg: Optional[float] = None,
    seat_height_m: Optional[float] = None,
    max_hip_flexion_deg: Optional[float] = None,
    movement_duration_s: Optional[float] = None,
    strength: Optional[Mapping[str, float]] = None,
    objective: str = "activation_squared",
    trials: Optional[int] = None,
    fine_step_cm: Optional[float] = None,
    fine_step_deg: Optional[float] = None,
    exhaustive: bool = False,
    fixed_hip_offset: bool = False,
    scenario: Optional[Scenario] = None,
    progress: Progress = None,
    plates: Optional[Mapping[str, str]] = None,
) -> MotionAdvice:
    """The advice for the person of a recording (``sitstand advise --from-motion FILE``): the
    recording (as :func:`analyze` reads it) is analysed without intervals, the seat taken from
    its seat-off hip heights (unless ``seat_height_m`` is given), and the advice for that body
    and seat set beside each measured rise. The person: ``height_m`` (m) and ``mass_kg`` (kg),
    or a scaled OpenSim ``model`` (``--model``); ``grf``: the recording's ground reactions
    (``--grf``: seat-off from the force; ``plates`` puts its plates, prefix → ``right``,
    ``left``, ``seat``, ``both`` or ``ignore``, whatever their position says: ``--plate``);
    ``from_s``/``to_s`` (s): one rise between these times instead of every rise found
    (``--from-s``/``--to-s``). The other arguments are :func:`advise`'s."""
    return MotionAdvice(_native.advise(**_advice_arguments(locals())))


def analyze(
    motion: Union[str, "os.PathLike[str]"],
    grf: Optional[Union[str, "os.PathLike[str]"]] = None,
    height_m: Optional[float] = None,
    mass_kg: Optional[float] = None,
    model: Optional[Union[str, "os.PathLike[str]"]] = None,
    from_s: Optional[float] = None,
    to_s: Optional[float] = None,
    trials: Optional[int] = None,
    objective: str = "activation_squared",
    scenario: Optional[Scenario] = None,
    plates: Optional[Mapping[str, str]] = None,
) -> Analysis:
    """One recording (``sitstand analyze --motion FILE``): an OpenSim motion or storage file
    (full-body models, OpenCap, sitstand's exports, recognised by their columns), with its
    ground reactions ``grf`` when given (any number of plates, each placed under a foot or the
    seat by its centre of pressure; ``plates`` places some by hand, prefix → ``right``, ``left``,
    ``seat``, ``both`` or ``ignore``, as ``--plate``); the person from ``height_m`` (m) and ``mass_kg`` (kg)
    or a scaled OpenSim ``model``; every rise found (or the one from ``from_s`` to ``to_s``, s),
    both legs, with intervals over ``trials`` random parameter sets (default: the scenario's;
    0: none). For many recordings, call it for each (the command line's
    ``analyze FILES_OR_FOLDERS…`` also writes ``recordings.html``)."""
    return Analysis(
        _native.analyze(
            _path(motion),
            _path(grf),
            height_m,
            mass_kg,
            _path(model),
            from_s,
            to_s,
            trials,
            objective,
            scenario,
            _plates(plates),
        )
    )


def muscles(scenario: Optional[Scenario] = None) -> Muscles:
    """The muscle table in use beside the paper's Table 1 (``sitstand muscles``)."""
    return Muscles(*_native.muscles(scenario))
