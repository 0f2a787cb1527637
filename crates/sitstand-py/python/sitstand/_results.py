"""The results of sitstand's calls: DataFrames, dictionaries, figures and the command line's
files. Every result pickles (for Dask, ``multiprocessing``, ``joblib``): the Rust results
themselves travel, not a recomputation.

Column names are those of the CSV files the command line writes, each naming its unit
(``_deg``, ``_nm``, ``_n``, ``_n_per_kg``, ``_s``, …). Forces and moments are per leg (the model is
one leg carrying half the head-arms-trunk). docs/python.md lists every column.
"""

from __future__ import annotations

import json
import os
import warnings
from functools import cached_property
from typing import Any, Dict, List, Optional, Union

import pandas as pd

from . import _native
from ._frames import frame

PathLike = Union[str, "os.PathLike[str]"]


class _Result:
    """Holds a native handle; pickles it alone (DataFrames are rebuilt on demand)."""

    _h: Any

    def __init__(self, handle: Any) -> None:
        self._h = handle

    def __getstate__(self) -> Dict[str, Any]:
        return {"_h": self._h}

    def __setstate__(self, state: Dict[str, Any]) -> None:
        self._h = state["_h"]


class Study(_Result):
    """The paper's whole study (``sitstand reproduce``): :func:`sitstand.reproduce`.

    - ``summary``: ``summary.json`` as a dict (the paper's quantities, per objective).
    - ``movements``: ``movements.csv``, one row per generated seat-off posture.
    - ``comparison``: ``comparison.json`` flattened, one row per quantity and sitstand column.
    - ``featured(name, objective)``: frames of a featured movement (Figs 4 and 6).
    - ``figures()``: every figure as SVG text; ``write(dir)``: the command line's files.
    """

    @cached_property
    def summary(self) -> Dict[str, Any]:
        """``summary.json``: postures generated, movements adopted and normal, rejections by
        filter, mean seat-off angles (deg), Table 2's static moments (N·m/kg), per objective
        the solvable movements, peak hip contact force statistics (N/kg per leg) and the Fig. 5
        fit (N/kg per degree), and the run's provenance."""
        return json.loads(self._h.summary_json())

    @cached_property
    def movements(self) -> pd.DataFrame:
        """``movements.csv``: one row per generated posture (grid order).

        ``hip_x_cm`` (hip behind the ankle at seat-off, cm), ``trunk_deg`` (trunk lean from
        vertical, deg, forward positive), ``seat_off_{hip,knee,ankle}_deg`` (seat-off hip flexion,
        knee flexion, ankle dorsiflexion, deg; NaN when the leg cannot reach), ``adopted``,
        ``normal`` (bool), ``reject_reason`` (the failed filters joined by ``;``, category), then
        per objective ``k`` (``activation_squared`` = J1, ``stress_squared`` = J2):
        ``feasible_{k}`` (nullable bool: every frame solved), ``peak_hjcf_{k}_n_per_kg`` (peak hip
        joint contact force, N per kg body mass, per leg); per joint ``peak_{moment}_nm_per_kg``
        and ``static_peak_{moment}_nm_per_kg`` (signed peak net moment, full dynamics and
        gravity only, N·m/kg; ``hip_extension``, ``knee_extension``, ``ankle_plantarflexion``);
        per objective ``infeasible_frames_{k}`` (nullable int), ``worst_joint_{k}`` (category),
        ``worst_shortfall_{k}_nm`` (unmet moment, N·m), ``peak_hip_extensor_force_{k}_n_per_kg``
        and ``peak_force_{muscle}_{k}_n_per_kg`` (N/kg). Missing values: rejected postures."""
        return frame(self._h.movements())

    @cached_property
    def comparison_records(self) -> List[Dict[str, Any]]:
        """``comparison.json`` as written: one dict per quantity the paper reports."""
        return json.loads(self._h.comparison_json())

    @cached_property
    def comparison(self) -> pd.DataFrame:
        """The comparison with the paper, one row per quantity and sitstand column: ``key``,
        ``label``, ``unit`` (the quantity's unit), ``paper``, ``paper_sd``, ``paper_source``,
        ``column`` (objective key, or ``all``), ``value``, ``sd`` and ``difference`` (sitstand −
        paper), in the quantity's unit."""
        rows = []
        for r in self.comparison_records:
            for v in r["sitstand"]:
                rows.append(
                    {
                        "key": r["key"],
                        "label": r["label"],
                        "unit": r["unit"],
                        "paper": r["paper"],
                        "paper_sd": r["paper_sd"],
                        "paper_source": r["paper_source"],
                        "column": v["column"],
                        "value": v["value"],
                        "sd": v["sd"],
                        "difference": v["difference"],
                    }
                )
        return pd.DataFrame(rows).astype({"paper_sd": float, "value": float, "sd": float, "difference": float})

    @property
    def objectives(self) -> List[str]:
        """The objectives solved, in configured order."""
        return list(self._h.objectives())

    @property
    def scenario(self) -> "_native.Scenario":
        return self._h.scenario()

    @property
    def body(self) -> Dict[str, Any]:
        """The body model used (SI units: m, kg, kg·m²)."""
        return json.loads(self._h.body_json())

    def featured(self, name: str = "normal", objective: Optional[str] = None) -> pd.DataFrame:
        """Frames of a featured movement — ``normal`` (Fig. 6a), ``min_hjcf`` (Fig. 6b) or
        ``max_hjcf`` (Fig. 6c) — under ``objective`` (default: the first); the columns of
        :attr:`Movement.frames`."""
        i = 0 if objective is None else self.objectives.index(_objective_key(objective))
        return frame(self._h.featured(name, i))

    def figures(self, sensitivity: Optional["Sensitivity"] = None) -> Dict[str, str]:
        """Every figure of the report, name → SVG text (Figs 5a–b with ``sensitivity``'s
        intervals when given)."""
        return dict(self._h.figures(None if sensitivity is None else sensitivity._h))

    def write(
        self, dir: PathLike, sensitivity: Optional["Sensitivity"] = None, overwrite: bool = False
    ) -> List[str]:
        """Writes ``sitstand reproduce``'s files as the result folder ``dir`` (byte-identical to
        the command line's, ``manifest.json`` included; the folder whole or as it was). As the
        command line: a folder holding another run's results is replaced only with
        ``overwrite=True`` (else :class:`InputError`), one holding files sitstand did not write
        never; a study may be written over a sensitivity run of itself, whose intervals it then
        shows (without ``sensitivity``). Returns the relative paths written."""
        paths, warning = self._h.write(
            os.fspath(dir), None if sensitivity is None else sensitivity._h, overwrite
        )
        if warning:
            warnings.warn(warning, stacklevel=2)
        return list(paths)

    def __repr__(self) -> str:
        s = self.summary
        return f"<sitstand.Study: {s['postures_generated']} postures, {s['movements_adopted']} movements adopted>"


def _objective_key(o: str) -> str:
    return {"J1": "activation_squared", "J2": "stress_squared"}.get(o, o)


class Movement(_Result):
    """One movement frame by frame (``sitstand movement``): :func:`sitstand.movement_results`."""

    @property
    def objectives(self) -> List[str]:
        return list(self._h.objectives())

    @cached_property
    def frames(self) -> pd.DataFrame:
        """``frames.csv`` of the first objective: one row per frame (per leg, SI units; angles
        in degrees).

        ``time_s``; ``{hip_flexion,knee_flexion,ankle_dorsiflexion}_deg``, ``…_velocity_deg_per_s``
        and ``…_acceleration_deg_per_s2`` (joint angles and their rates); ``{hip_extension,
        knee_extension,ankle_plantarflexion}_moment_nm`` (net joint moment, full dynamics, N·m)
        and ``static_…_moment_nm`` (gravity only); ``hip_joint_force_{x,y}_n`` (the thigh's
        force on the trunk at the hip from inverse dynamics, N, x forward, y up); per muscle
        ``force_{m}_n`` (N), ``fmax_{m}_n`` (its maximum force at that frame, N),
        ``fibre_length_ratio_{m}`` (fibre / optimal fibre length, 1) and
        ``fibre_length_rate_{m}_per_s`` (1/s); ``hjcf_{x,y}_n`` and ``hjcf_n`` (hip joint contact
        force, components and magnitude, N); ``feasible`` (bool: the frame was solved);
        ``reserve_{hip,knee,ankle}_nm`` (moment the muscles could still add, N·m);
        ``line_of_action_{m}_{x,y}`` (unit vector of each hip muscle's pull, 1);
        ``unmet_joint`` (category) and ``unmet_moment_nm`` (N·m) for a frame not solved.
        Muscles ``m``: iliopsoas, gluteus_maximus, vastus, rectus_femoris, hamstrings,
        tibialis_anterior, soleus, gastrocnemius; hip muscles (lines of action): iliopsoas,
        gluteus_maximus, rectus_femoris, hamstrings (see docs/python.md)."""
        return frame(self._h.frames(0))

    def frames_of(self, objective: str) -> pd.DataFrame:
        """The frames under one of the requested objectives."""
        return frame(self._h.frames(self.objectives.index(_objective_key(objective))))

    @cached_property
    def info(self) -> Dict[str, Any]:
        """``movement.json``: posture, seat-off angles (deg), adoption, feasibility, worst
        shortfall (N·m), peak hip contact force (N/kg per leg) and its time (s), peak moments
        (N·m/kg)."""
        return json.loads(self._h.info_json(0))

    @property
    def body(self) -> Dict[str, Any]:
        """``body.json``: every segment parameter as used (SI units)."""
        return json.loads(self._h.body_json())

    def figures(self) -> Dict[str, str]:
        """Figs 4 and 6 of the movement, name → SVG text."""
        return dict(self._h.figures())

    def write(self, dir: PathLike, overwrite: bool = False) -> List[str]:
        """Writes ``sitstand movement``'s files under ``dir`` (byte-identical)."""
        return list(self._h.write(os.fspath(dir), overwrite))

    def __repr__(self) -> str:
        i = self.info
        return f"<sitstand.Movement hip {i['hip_x_cm']} cm, trunk {i['trunk_deg']}°, feasible={i['feasible']}>"


class Sensitivity(_Result):
    """A sensitivity run (``sitstand sensitivity``): :func:`sitstand.sensitivity`."""

    @cached_property
    def summary(self) -> Dict[str, Any]:
        """``sensitivity.json``: trials, seed, the perturbations, and per objective the solvable
        solutions, the spread (min, p05, median, p95, max) of the Fig. 5 slope (N/kg per
        degree), intercept (N/kg), R², the normal movements' mean peak HJCF (N/kg) and the
        seat-off hip flexion of the least-force movement (deg), and how often each finding
        holds."""
        return json.loads(self._h.summary_json())

    @cached_property
    def trials(self) -> pd.DataFrame:
        """``trials.csv``: one row per trial and objective. ``trial``, ``objective`` (category),
        the sampled parameters ``pcsa_{m}_cm2`` (cm²), ``moment_arm_{m}_{joint}_m`` (m) and
        ``k_{m}`` (1), then ``optimal_movements`` (count), ``slope_n_per_kg_per_deg``,
        ``intercept_n_per_kg``, ``r_squared``, ``normal_mean_peak_hjcf_n_per_kg`` (N/kg),
        ``min_peak_hjcf_hip_x_cm`` (cm), ``min_peak_hjcf_trunk_deg``,
        ``min_peak_hjcf_seat_off_hip_deg`` (deg), ``finding1``, ``finding2`` (bool)."""
        return frame(self._h.trials())

    @cached_property
    def movements(self) -> pd.DataFrame:
        """``movements_uncertainty.csv``: one row per adopted movement and objective.
        ``hip_x_cm``, ``trunk_deg``, ``seat_off_{hip,knee,ankle}_deg``, ``normal``, ``objective``,
        ``feasible_fraction`` (of the trials), ``peak_hjcf_{mean,sd,p025,p975}_n_per_kg`` (peak
        hip contact force over the trials in which the movement is solvable, N/kg per leg)."""
        return frame(self._h.movements())

    def write(self, dir: PathLike, overwrite: bool = False) -> List[str]:
        """Writes ``sitstand sensitivity``'s files under ``dir`` (byte-identical)."""
        return list(self._h.write(os.fspath(dir), overwrite))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Sensitivity) and self._h == other._h

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"<sitstand.Sensitivity: {self.summary['trials']} trials, seed {self.summary['seed']}>"


class SensitivityShard(_Result):
    """The trials ``start..stop`` of a sensitivity run, for :func:`sitstand.merge_sensitivity`."""

    @property
    def range(self) -> tuple:
        """``(start, stop)``: the shard's trials (0-based, ``stop`` excluded)."""
        return tuple(self._h.range)

    @property
    def trials(self) -> int:
        """Trials of the whole run."""
        return int(self._h.trials)

    def write(self, dir: PathLike, overwrite: bool = False) -> List[str]:
        """Writes ``sensitivity_shard.json`` under ``dir`` (what ``sitstand sensitivity
        --trials-range`` writes; ``sitstand merge-sensitivity`` reads it)."""
        return list(self._h.write(os.fspath(dir), overwrite))

    @classmethod
    def read(cls, path: PathLike) -> "SensitivityShard":
        """A shard file, or a directory holding ``sensitivity_shard.json``."""
        return cls(_native.SensitivityShardHandle.read(os.fspath(path)))

    def __repr__(self) -> str:
        a, b = self.range
        return f"<sitstand.SensitivityShard trials {a}..{b} of {self.trials}>"


class Sweep(_Result):
    """A sweep (``sitstand sweep``): :func:`sitstand.sweep`."""

    @cached_property
    def result(self) -> Dict[str, Any]:
        """``sweep.json``: the parameters and, per point, its values and per objective its
        headline quantities (and intervals with trials)."""
        return json.loads(self._h.result_json())

    @cached_property
    def table(self) -> pd.DataFrame:
        """``sweep.csv``: one row per point and objective. The swept keys (in their units),
        ``seat_height_m``, ``hip_above_seat_m``, ``seat_off_hip_height_m``, ``body_height_m`` (m),
        ``body_mass_kg``, ``movement_duration_s``, ``postures_generated``,
        ``movements_adopted``, ``movements_normal`` (counts), the normal movements' mean and SD
        peak hip extension moment (N·m/kg) and impulse (N·m·s/kg), ``objective`` (category),
        ``movements_feasible``, ``normal_movements_feasible``, ``normal_{mean,sd}_peak_hjcf_n_per_kg``,
        ``min_peak_hjcf_n_per_kg`` with its ``hip_x_cm``, ``trunk_deg``, ``seat_off_hip_deg``,
        the Fig. 5 fit (``slope_n_per_kg_per_deg``, ``intercept_n_per_kg``, ``r_squared``),
        ``trials`` and the ``_p05``/``_median``/``_p95`` of the quantities with intervals."""
        return frame(self._h.table())

    def figures(self) -> Dict[str, str]:
        """One figure per swept parameter, name → SVG text."""
        return dict(self._h.figures())

    def write(self, dir: PathLike, overwrite: bool = False) -> List[str]:
        """Writes ``sitstand sweep``'s files under ``dir`` (byte-identical)."""
        return list(self._h.write(os.fspath(dir), overwrite))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Sweep) and self._h == other._h

    __hash__ = None  # type: ignore[assignment]


class SweepShard(_Result):
    """The trials ``start..stop`` of a sweep with trials, for :func:`sitstand.merge_sweep`."""

    @property
    def range(self) -> tuple:
        return tuple(self._h.range)

    def write(self, dir: PathLike, overwrite: bool = False) -> List[str]:
        """Writes ``sweep_shard.json`` under ``dir`` (``sitstand merge-sweep`` reads it)."""
        return list(self._h.write(os.fspath(dir), overwrite))

    @classmethod
    def read(cls, path: PathLike) -> "SweepShard":
        return cls(_native.SweepShardHandle.read(os.fspath(path)))


class _AdviceMovements(_Result):
    """The advised and the typical movement of an advice, frame by frame."""

    @cached_property
    def advised(self) -> Optional[pd.DataFrame]:
        """Frames of the advised movement (the columns of :attr:`Movement.frames`), if any."""
        c = self._h.frames("advised")
        return None if c is None else frame(c)

    @cached_property
    def typical(self) -> Optional[pd.DataFrame]:
        """Frames of the typical normal movement it is compared with, if any."""
        c = self._h.frames("typical")
        return None if c is None else frame(c)


class Advice(_AdviceMovements):
    """The movement of least hip contact force for one person (``sitstand advise``)."""

    @cached_property
    def advice(self) -> Dict[str, Any]:
        """``advice.json``: the person, the search, the advised movement (feet position cm,
        trunk lean deg, seat-off angles deg, peak hip contact force N and body weights) and the
        typical one, the interval with trials, and the plain-language summary."""
        return json.loads(self._h.advice_json())

    @property
    def summary(self) -> List[str]:
        """The advice in plain language, line by line (what the command line prints)."""
        return list(self.advice["summary"])


    @property
    def scenario(self) -> "_native.Scenario":
        """The person's scenario (the base scenario with the request applied)."""
        return self._h.scenario()

    def figures(self) -> Dict[str, str]:
        return dict(self._h.figures())

    def write(self, dir: PathLike, overwrite: bool = False) -> List[str]:
        """Writes ``sitstand advise``'s files under ``dir`` (byte-identical)."""
        return list(self._h.write(os.fspath(dir), overwrite))


class MotionAdvice(_AdviceMovements):
    """The advice for the person of a recording, beside each of its rises (``sitstand advise
    --from-motion FILE``): :func:`sitstand.advise_from_motion`."""

    @cached_property
    def from_motion(self) -> Dict[str, Any]:
        """``from_motion.json``: the recording's seat-off hip height and the seat it implies (m;
        ``seat_from_recording``), the advice (as ``advice.json``), each rise beside it and the
        plain-language comparison."""
        return json.loads(self._h.motion_advice_json())

    @cached_property
    def advice(self) -> Dict[str, Any]:
        """``advice.json``: the advice for the recording's person and seat (see
        :attr:`Advice.advice`)."""
        return json.loads(self._h.advice_json())

    @property
    def summary(self) -> List[str]:
        """What the command line prints after the seat: each rise beside the advice, then the
        advice, line by line."""
        return list(self.from_motion["summary"]) + list(self.advice["summary"])

    @cached_property
    def rises(self) -> pd.DataFrame:
        """``from_motion.json``'s rises, one row per rise and leg: ``rise``, ``leg``
        (category), the measured seat-off posture ``seat_off_hip_x_cm`` (hip behind the ankle,
        cm), ``seat_off_trunk_deg`` (forward lean, deg), ``seat_off_hip_height_m`` (m),
        ``seat_off_{hip_flexion,knee_flexion,ankle_dorsiflexion}_deg``; ``peak_hjcf_n`` (the
        measured rise's peak hip contact force, N, missing when a frame was not solved); and
        the advised minus the measured ``ankles_forward_cm`` (cm, positive: feet further
        forward), ``trunk_more_deg`` (deg, positive: lean further forward) and
        ``peak_hjcf_change_n`` (N), missing without an advised movement."""
        return frame(self._h.rises())


    @property
    def scenario(self) -> "_native.Scenario":
        """The scenario the advice was computed in (the person's body, the recording's seat)."""
        return self._h.scenario()

    @property
    def warnings(self) -> List[str]:
        """The recording's warnings (what the command line prints on stderr)."""
        return list(self._h.warnings())

    def figures(self) -> Dict[str, str]:
        """The advice figures, name → SVG text (as written under ``figures/``)."""
        return dict(self._h.figures())

    def write(self, dir: PathLike, overwrite: bool = False) -> List[str]:
        """Writes ``sitstand advise --from-motion FILE``'s files as the result folder ``dir``
        (byte-identical: ``advice.json``, ``from_motion.json``, the figures and
        ``manifest.json``; the command line's folder policy)."""
        return list(self._h.write(os.fspath(dir), overwrite))

    def __repr__(self) -> str:
        m = self.from_motion
        return f"<sitstand.MotionAdvice: {len(m['rises'])} rise(s) and legs, seat {m['seat_height_m']:.3f} m>"


class Analysis(_Result):
    """One recording analysed (``sitstand analyze --motion FILE``): :func:`sitstand.analyze`.
    Every rise found, both legs (docs/measured.md)."""

    @cached_property
    def recording(self) -> Dict[str, Any]:
        """``recording.json``: the source, the coordinate set and how it was recognised, the
        person, the sampling and filtering, the force plates, the rises and the warnings."""
        return json.loads(self._h.recording_json())

    @cached_property
    def rises(self) -> pd.DataFrame:
        """The recording's rows of ``recordings.csv``: one per rise and leg — seat-off and end
        of rise (s), the seat-off posture (``seat_off_hip_x_cm``, ``…_trunk_deg``,
        ``…_hip_height_m``, joint angles in deg), peak moments (N·m/kg), ``feasible``, peak hip
        contact force (``peak_hjcf_n`` N, ``…_n_per_kg``, ``…_body_weights``) and its time (s),
        its interval over random parameter sets (N), the residual with force plates and the
        paper's map (see docs/measured.md)."""
        return frame(self._h.rises())

    @cached_property
    def kinematics(self) -> pd.DataFrame:
        """``kinematics.csv``: the whole recording frame by frame (time s, the rise each frame
        belongs to, segment orientations and joint angles in deg)."""
        return frame(self._h.kinematics())

    @property
    def legs(self) -> List[tuple]:
        """``(rise, leg)`` pairs analysed (rises numbered as in the files, legs ``right``/``left``)."""
        return [tuple(x) for x in self._h.legs()]

    def frames(self, rise: Optional[int] = None, leg: Optional[str] = None) -> pd.DataFrame:
        """``rise_N/frames_{leg}.csv`` (the columns of :attr:`Movement.frames`); default: the
        first rise and leg analysed."""
        first = self.legs[0]
        return frame(self._h.frames(first[0] if rise is None else rise, first[1] if leg is None else leg))

    def rise(self, rise: int) -> Dict[str, Any]:
        """``rise_N/movement.json``."""
        return json.loads(self._h.rise_json(rise))

    @property
    def warnings(self) -> List[str]:
        """The recording's warnings as the command line prints them: its own, then one line per
        kind of the rises' warnings, naming the rises and legs it applies to (each rise's own
        lines: ``rise(k)["warnings"]``)."""
        return list(self._h.warnings())

    @cached_property
    def video(self) -> Optional[Dict[str, Any]]:
        """For keypoints (:func:`sitstand.analyze_keypoints`, :func:`sitstand.from_video`): what
        was read from them and how well (docs/video.md) — ``model``; ``side`` analysed and
        ``side_chosen_by``; ``frames`` and ``seen_frames`` (the side's shoulder, hip, knee and
        ankle seen); ``from_s``, ``to_s``, ``frame_rate_hz``, ``resampled``; ``interpolated_s``
        (spans of unseen frames filled, [from, to] s); the camera's ``roll_deg`` and
        ``roll_from``, ``facing``, ``scale_m_per_px``, ``obliquity_deg`` (None when the far side
        is not seen) and the ``expected_segment_error_deg``/``expected_joint_error_deg`` it
        implies; ``lowpass_cutoff_hz``; ``noise`` (each segment angle's noise, deg, measured on
        the standing frames); ``foot_pitch_deg``; ``rise_noise`` (each rise's peak and seat-off
        spread over re-analyses with that noise) and ``warnings``. None for a motion file."""
        text = self._h.video_json()
        return None if text is None else json.loads(text)

    def figures(self) -> Dict[str, str]:
        """Each rise's figures (what :meth:`write` puts under ``rise_N/``: Figs 4 and 6 of the
        rise's first leg), ``"rise_N/NAME"`` → SVG text."""
        return dict(self._h.figures())

    def __repr__(self) -> str:
        return f"<sitstand.Analysis: {len(self.legs)} rise legs, {len(self.warnings)} warnings>"

    def write(self, dir: PathLike, figures: bool = True, overwrite: bool = False) -> List[str]:
        """Writes ``sitstand analyze --motion FILE``'s files under ``dir`` (byte-identical;
        ``figures=False`` as ``--no-figures``)."""
        return list(self._h.write(os.fspath(dir), figures, overwrite))


class Muscles:
    """The muscle table in use beside the paper's Table 1 (``sitstand muscles``)."""

    def __init__(self, report_json: str, text: str) -> None:
        self.report: Dict[str, Any] = json.loads(report_json)
        """``sitstand muscles --json``: the table's source and digest, the model, and per group
        its members, fit quality and moment arms (m)."""
        self._text = text

    @property
    def groups(self) -> pd.DataFrame:
        """One row per muscle group (the report's ``groups``, nested fields flattened)."""
        return pd.json_normalize(self.report["groups"])

    def __str__(self) -> str:
        return self._text
