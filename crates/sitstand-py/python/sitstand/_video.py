"""From a video to hip load (docs/video.md): pose estimation with MediaPipe's BlazePose
(``mediapipe`` 0.10.14, the optional extra ``sitstand[video]``) and the keypoints' analysis by
the library (``sitstand.analyze_keypoints``)."""

from __future__ import annotations

import json
import math
import os
import sys
import time
import warnings
from typing import Any, Callable, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np
import pandas as pd

from . import _native
from ._native import ArgumentError, InputError, Scenario
from ._progress import callback
from ._results import Analysis

PathLike = Union[str, "os.PathLike[str]"]

#: BlazePose's 33 landmarks in their order (MediaPipe's ``PoseLandmark``, lower case): the
#: ``NAME`` of the keypoint columns ``NAME_x_px``, ``NAME_y_px``, ``NAME_visibility``.
LANDMARKS: Tuple[str, ...] = tuple(_native.BLAZEPOSE_LANDMARKS)

#: The columns of the keypoints' CSV form, in order.
COLUMNS: Tuple[str, ...] = ("time_s",) + tuple(
    f"{n}_{c}" for n in LANDMARKS for c in ("x_px", "y_px", "visibility")
)

#: What to install for :func:`from_video` (the error without it says so).
INSTALL = (
    "pip install sitstand[video]  (or the smaller set the tests use, without jax and GUI OpenCV: "
    "python -m sitstand.install_video)"
)

#: The highest rate frames are sampled at (Hz): a faster video has every k-th frame read.
MAX_RATE_HZ = 30.0


#: BlazePose's landmark models by ``model_complexity``.
MODELS = {0: "pose_landmark_lite.tflite", 1: "pose_landmark_full.tflite", 2: "pose_landmark_heavy.tflite"}


def _check_model(mp_pose: Any, model_complexity: Any) -> None:
    """The landmark model of ``model_complexity`` is in mediapipe's package: else mediapipe
    would download it (0.10.14's wheel ships the full model, 1, alone), and sitstand runs
    offline."""
    if model_complexity not in MODELS or isinstance(model_complexity, bool):
        raise ArgumentError(f"model_complexity: {model_complexity!r}; allowed: 0 (lite), 1 (full), 2 (heavy)")
    folder = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(mp_pose.__file__))), "modules", "pose_landmark")
    here = [c for c, name in MODELS.items() if os.path.isfile(os.path.join(folder, name))]
    if model_complexity not in here:
        raise ArgumentError(
            f"model_complexity: {model_complexity} needs {MODELS[model_complexity]}, which is not in "
            f"mediapipe's package ({folder}): mediapipe would download it, and sitstand works offline; "
            f"allowed here: {', '.join(map(str, here)) or 'none'} (mediapipe 0.10.14's wheel ships 1, full)"
        )


def frame_step(fps: float) -> int:
    """Every k-th frame is read: k the least that keeps the rate at ``MAX_RATE_HZ`` (1 % over
    allowed, so that a phone's 60.04 fps is read at 30.02 Hz, not 20)."""
    return max(1, math.ceil(fps / (MAX_RATE_HZ * 1.01)))


def _modules() -> Tuple[Any, Any]:
    """``(cv2, mediapipe.solutions.pose)``, or an ImportError saying what to install."""
    try:
        import cv2  # noqa: F401

        with warnings.catch_warnings():
            # protobuf 4.25 on mediapipe's generated code: "GetPrototype() is deprecated".
            warnings.filterwarnings("ignore", message=".*GetPrototype", category=UserWarning)
            from mediapipe.python.solutions import pose
    except ImportError as e:
        raise ImportError(
            f"sitstand.from_video needs the optional extra 'video' (MediaPipe's pose model and "
            f"OpenCV), which is not installed here ({e}): {INSTALL}"
        ) from e
    return cv2, pose


def keypoints_text(keypoints: pd.DataFrame) -> str:
    """The CSV form of docs/video.md of a keypoint DataFrame: the comment line from its
    ``attrs`` (``model``, ``image_width_px``, ``image_height_px``) when they are there, then the
    columns as they are (the library names any it does not read), NaN as an empty cell."""
    if not isinstance(keypoints, pd.DataFrame):
        raise ArgumentError(f"keypoints: a {type(keypoints).__name__} is not a DataFrame")
    lines = []
    model = keypoints.attrs.get("model", "blazepose")
    w, h = keypoints.attrs.get("image_width_px"), keypoints.attrs.get("image_height_px")
    head = f"# sitstand keypoints v1; model {model}"
    if w is not None and h is not None:
        head += f"; image {_number(w)}x{_number(h)} px"
    lines.append(head + "\n")
    lines.append(keypoints.to_csv(index=False, na_rep="", lineterminator="\n"))
    return "".join(lines)


def _number(v: Any) -> str:
    x = float(v)
    return str(int(x)) if x.is_integer() else repr(x)


def _json_text(keypoints: Mapping[str, Any]) -> str:
    try:
        return json.dumps(keypoints, allow_nan=False)
    except ValueError:
        raise ArgumentError(
            "keypoints: the JSON form holds NaN or infinity; a missing point is null (docs/video.md)"
        ) from None
    except TypeError as e:
        raise ArgumentError(f"keypoints: not the JSON form of docs/video.md ({e})") from None


def analyze_keypoints(
    keypoints: Union[PathLike, pd.DataFrame, Mapping[str, Any]],
    *,
    height_m: Optional[float] = None,
    mass_kg: Optional[float] = None,
    side: Optional[str] = None,
    frame_rate_hz: Optional[float] = None,
    keypoint_cutoff_hz: Optional[float] = None,
    from_s: Optional[float] = None,
    to_s: Optional[float] = None,
    trials: Optional[int] = None,
    objective: str = "activation_squared",
    scenario: Optional[Scenario] = None,
    name: Optional[str] = None,
) -> Analysis:
    """A recording given as 2-D keypoints (``sitstand analyze KEYPOINTS_FILE``; docs/video.md):

    - ``keypoints``: a path to any keypoint file the library reads (sitstand's CSV or JSON
      form, OpenPose BODY_25 frames, a Sports2D/Pose2Sim ``.trc``; recognised by content), a
      DataFrame in the CSV form (``time_s``, ``NAME_x_px``, ``NAME_y_px``, ``NAME_visibility``;
      ``attrs["image_width_px"]``/``["image_height_px"]`` when known — what
      :func:`from_video` returns), or the JSON form as a dict;
    - the person: ``height_m`` (m; it sets the pixel scale) and ``mass_kg`` (kg), the
      scenario's otherwise;
    - ``side``: ``"right"`` or ``"left"``, the side nearer the camera (default: chosen by the
      landmarks' visibility, and stated in ``.video``);
    - ``frame_rate_hz``: the frame rate of files that do not record times (OpenPose);
    - ``keypoint_cutoff_hz``: the low-pass cutoff of the keypoints' angles (Hz; default the
      library's for video, ``--keypoint-cutoff-hz``);
    - ``from_s``/``to_s``, ``trials``, ``objective``, ``scenario``: as :func:`sitstand.analyze`;
    - ``name``: the recording's name for a DataFrame or dict (default ``keypoints``).

    Returns what :func:`sitstand.analyze` returns (``.rises``, ``.figures()``, ``.write(dir)``),
    with the video's summary in ``.video``."""
    if isinstance(keypoints, pd.DataFrame):
        source, text = name or "keypoints", keypoints_text(keypoints)
    elif isinstance(keypoints, Mapping):
        source, text = name or "keypoints", _json_text(keypoints)
    elif isinstance(keypoints, (str, os.PathLike)):
        source, text = os.fspath(keypoints), None
        if name is not None:
            raise ArgumentError("name: only for keypoints given as a DataFrame or a dict (a file is named by its path)")
    else:
        raise ArgumentError(
            f"keypoints: a {type(keypoints).__name__}; allowed: a path, a DataFrame in the CSV form "
            "or the JSON form as a dict (docs/video.md)"
        )
    return Analysis(
        _native.analyze_keypoints(
            source,
            text,
            height_m,
            mass_kg,
            side,
            frame_rate_hz,
            keypoint_cutoff_hz,
            from_s,
            to_s,
            trials,
            objective,
            scenario,
        )
    )


class VideoAnalysis:
    """A video analysed (:func:`sitstand.from_video`): the keypoints pose estimation found and
    the recording analysis of them. Pickles (the keypoints and the analysis travel).

    - ``keypoints``: DataFrame in the CSV form of docs/video.md, one row per frame read
      (``time_s``, then ``NAME_x_px``, ``NAME_y_px`` in image pixels, y down, and
      ``NAME_visibility`` 0–1 for BlazePose's 33 landmarks; NaN where no person was found);
      ``attrs``: ``model``, ``image_width_px``, ``image_height_px``, ``video``, ``fps``,
      ``frame_step``;
    - ``analysis``: what :func:`sitstand.analyze` returns (``.rises``, ``.figures()``,
      ``.write(dir)``, ``.video``);
    - ``frames``, ``frames_with_pose``: frames read, and those in which a person was found;
    - ``seconds``, ``frames_per_s``: the pose estimation's wall time and speed."""

    def __init__(self, keypoints: pd.DataFrame, analysis: Analysis, seconds: float) -> None:
        self.keypoints = keypoints
        self.analysis = analysis
        self.seconds = seconds

    @property
    def frames(self) -> int:
        return len(self.keypoints)

    @property
    def frames_with_pose(self) -> int:
        return int(self.keypoints["left_hip_x_px"].notna().sum())

    @property
    def frames_per_s(self) -> float:
        return self.frames / self.seconds if self.seconds > 0 else math.inf

    @property
    def rises(self) -> pd.DataFrame:
        """``analysis.rises``."""
        return self.analysis.rises

    @property
    def video(self) -> Optional[Dict[str, Any]]:
        """``analysis.video``: the side used, the scale, the camera's roll and obliquity, the
        keypoint noise and the warnings."""
        return self.analysis.video

    def figures(self) -> Dict[str, str]:
        return self.analysis.figures()

    def write(self, dir: PathLike, figures: bool = True, overwrite: bool = False) -> List[str]:
        """``analysis.write``: ``sitstand analyze KEYPOINTS_FILE``'s files under ``dir``."""
        return self.analysis.write(dir, figures=figures, overwrite=overwrite)

    def keypoints_csv(self) -> str:
        """The keypoints as the CSV file the command line reads (``sitstand analyze FILE``)."""
        return keypoints_text(self.keypoints)

    def __repr__(self) -> str:
        return (
            f"<sitstand.VideoAnalysis: {self.frames} frames, a person in {self.frames_with_pose}, "
            f"{len(self.analysis.rises)} rise rows>"
        )


class _TextBar:
    """A progress line on stderr, for ``progress=True`` without ``tqdm``."""

    def __init__(self) -> None:
        self._last = -1.0

    def __call__(self, done: int, total: int) -> None:
        now = time.monotonic()
        if done < total and now - self._last < 0.5:
            return
        self._last = now
        width = 30
        filled = int(width * done / total) if total else width
        sys.stderr.write(f"\rpose: [{'#' * filled}{'.' * (width - filled)}] {done}/{total} frames")
        if done >= total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def _progress(progress: Any) -> Tuple[Optional[Callable[[int, int], None]], Optional[Any]]:
    """The ``(done, total)`` callable for ``progress`` and a bar to close after (``True``:
    a ``tqdm`` bar when ``tqdm`` is installed, a line on stderr otherwise)."""
    if progress is True:
        try:
            from tqdm.auto import tqdm
        except ImportError:
            return _TextBar(), None
        bar = tqdm(total=0, unit="frame", desc="pose")
        return callback(bar), bar
    if progress is False:
        return None, None
    return callback(progress), None


def pose_keypoints(
    path: PathLike,
    *,
    progress: Any = None,
    model_complexity: int = 1,
) -> pd.DataFrame:
    """BlazePose's keypoints of every frame of a video (sampled at ≤ 30 Hz), as the DataFrame
    :attr:`VideoAnalysis.keypoints` describes. Needs the extra ``video``."""
    cv2, mp_pose = _modules()
    _check_model(mp_pose, model_complexity)
    shown = os.fspath(path)
    if not os.path.isfile(shown):
        raise InputError(f"video: {shown}: no such file")
    capture = cv2.VideoCapture(shown)
    try:
        if not capture.isOpened():
            raise InputError(f"video: {shown}: OpenCV cannot read it as a video")
        fps = float(capture.get(cv2.CAP_PROP_FPS))
        if not (math.isfinite(fps) and 0 < fps <= 1000):
            raise InputError(f"video: {shown}: the container states no usable frame rate ({fps})")
        step = frame_step(fps)
        count = int(capture.get(cv2.CAP_PROP_FRAME_COUNT))
        total = max(0, -(-count // step))
        if total > _native.MAX_KEYPOINT_FRAMES:
            raise InputError(
                f"video: {shown}: {total} frames to read at {fps / step:.4g} Hz, more than the "
                f"{_native.MAX_KEYPOINT_FRAMES} a keypoint series may hold: give a shorter video"
            )
        report, bar = _progress(progress)
        rows: List[np.ndarray] = []
        size: Optional[Tuple[int, int]] = None
        missing = np.full(3 * len(LANDMARKS), np.nan)
        try:
            with warnings.catch_warnings(), mp_pose.Pose(
                static_image_mode=False,
                model_complexity=model_complexity,
                smooth_landmarks=True,
                enable_segmentation=False,
                min_detection_confidence=0.5,
                min_tracking_confidence=0.5,
            ) as pose:
                warnings.filterwarnings("ignore", message=".*GetPrototype", category=UserWarning)
                index = 0
                while capture.grab():
                    if index % step == 0:
                        ok, image = capture.retrieve()
                        if not ok:
                            break
                        h, w = image.shape[:2]
                        if size is None:
                            size = (w, h)
                        found = pose.process(cv2.cvtColor(image, cv2.COLOR_BGR2RGB)).pose_landmarks
                        row = np.empty(1 + 3 * len(LANDMARKS))
                        # The frame's own timestamp (variable-frame-rate phone videos), unless
                        # the container gives none that increases: then index / fps.
                        stamp = capture.get(cv2.CAP_PROP_POS_MSEC) / 1000.0
                        previous = rows[-1][0] if rows else -math.inf
                        row[0] = stamp if math.isfinite(stamp) and stamp > previous and (index == 0 or stamp > 0) else index / fps
                        if row[0] <= previous:
                            row[0] = index / fps
                        if found is None:
                            row[1:] = missing
                        else:
                            row[1:] = [
                                v
                                for p in found.landmark
                                for v in (p.x * w, p.y * h, p.visibility)
                            ]
                        rows.append(row)
                        if len(rows) > _native.MAX_KEYPOINT_FRAMES:
                            raise InputError(
                                f"video: {shown}: more than {_native.MAX_KEYPOINT_FRAMES} frames "
                                "to read, the most a keypoint series may hold: give a shorter video"
                            )
                        if report is not None:
                            report(len(rows), max(total, len(rows)))
                    index += 1
            if report is not None and rows:
                report(len(rows), len(rows))
        finally:
            if bar is not None:
                bar.close()
    finally:
        capture.release()
    if not rows:
        raise InputError(f"video: {shown}: no frame could be decoded")
    keypoints = pd.DataFrame(np.vstack(rows), columns=list(COLUMNS))
    keypoints.attrs.update(
        {
            "model": "blazepose",
            "model_complexity": model_complexity,
            "image_width_px": size[0],
            "image_height_px": size[1],
            "video": shown,
            "fps": fps,
            "frame_step": step,
        }
    )
    return keypoints


def from_video(
    path: PathLike,
    *,
    height_m: Optional[float] = None,
    mass_kg: Optional[float] = None,
    side: Optional[str] = None,
    progress: Any = None,
    model_complexity: int = 1,
    keypoint_cutoff_hz: Optional[float] = None,
    from_s: Optional[float] = None,
    to_s: Optional[float] = None,
    trials: Optional[int] = None,
    objective: str = "activation_squared",
    scenario: Optional[Scenario] = None,
) -> VideoAnalysis:
    """A side-view video of a person standing up → each rise's joint moments, muscle forces and
    hip contact force (docs/video.md), on this machine: BlazePose (MediaPipe 0.10.14's
    ``pose_landmark_full``, ``model_complexity=1``, shipped inside its wheel with the pose
    detector; 0, lite, and 2, heavy, only when their model files have been put beside it:
    mediapipe would download them) finds the 33 landmarks in each frame (sampled at ≤ 30 Hz; times from the frame index
    and the container's frame rate), then :func:`analyze_keypoints` analyses them.

    ``height_m`` (m; it sets the pixel scale) and ``mass_kg`` (kg): the person (the scenario's
    otherwise); ``side``: ``"right"``/``"left"``, the side facing the camera (default: by
    visibility); ``progress``: a callable ``(done, total)`` counting frames, a ``tqdm`` bar, or
    ``True`` for a bar on stderr; the other arguments as :func:`sitstand.analyze`.

    Needs the optional extra: ``pip install sitstand[video]`` (else an ImportError saying so)."""
    # Arguments checked before the pose estimation, not after it (the native call checks them
    # again, with the person's ranges).
    if side not in (None, "auto", "right", "left"):
        raise ArgumentError(
            f"side: '{side}' is not a side; allowed: right, left, auto (the side nearer the camera, by visibility)"
        )
    if objective not in ("activation_squared", "J1", "stress_squared", "J2"):
        raise ArgumentError(
            f"objective: '{objective}' is not an objective; allowed: activation_squared (J1), stress_squared (J2)"
        )
    t0 = time.perf_counter()
    keypoints = pose_keypoints(path, progress=progress, model_complexity=model_complexity)
    seconds = time.perf_counter() - t0
    analysis = Analysis(
        _native.analyze_keypoints(
            os.fspath(path),
            keypoints_text(keypoints),
            height_m,
            mass_kg,
            side,
            None,
            keypoint_cutoff_hz,
            from_s,
            to_s,
            trials,
            objective,
            scenario,
        )
    )
    return VideoAnalysis(keypoints, analysis, seconds)
