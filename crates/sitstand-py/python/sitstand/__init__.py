"""sitstand: musculoskeletal simulation of the sit-to-stand movement (Inai et al. 2018, and
beyond), from Python.

One call per command of the ``sitstand`` command line, results as pandas DataFrames (numpy
arrays inside), dictionaries, SVG figures and the command line's files (byte-identical)::

    import sitstand
    study = sitstand.reproduce()
    study.summary["movements_adopted"]      # 716
    study.movements                         # movements.csv as a DataFrame
    frames = sitstand.movement(14, 11)      # frames.csv of one movement
    video = sitstand.from_video("rise.mp4", height_m=1.7, mass_kg=70)  # needs sitstand[video]

Long calls run without the GIL, stop on Ctrl-C (``KeyboardInterrupt``) and take
``progress=`` (a callable ``(done, total)`` or a ``tqdm`` bar). Bad input raises
``sitstand.InputError`` (a ``ValueError``; ``ConfigError`` for a scenario, ``ArgumentError`` for
an argument) with the command line's message. See docs/python.md.
"""

from ._native import (
    DEFAULT_TOML,
    ArgumentError,
    ConfigError,
    InputError,
    Scenario,
    __version__,
)
from ._api import (
    advise,
    advise_from_motion,
    analyze,
    merge_sensitivity,
    merge_sweep,
    movement,
    movement_results,
    muscles,
    reproduce,
    sensitivity,
    sweep,
)
from ._video import LANDMARKS, VideoAnalysis, analyze_keypoints, from_video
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

__all__ = [
    "DEFAULT_TOML",
    "Advice",
    "Analysis",
    "ArgumentError",
    "ConfigError",
    "InputError",
    "LANDMARKS",
    "MotionAdvice",
    "Movement",
    "Muscles",
    "Scenario",
    "Sensitivity",
    "SensitivityShard",
    "Study",
    "Sweep",
    "SweepShard",
    "VideoAnalysis",
    "__version__",
    "advise",
    "advise_from_motion",
    "analyze",
    "analyze_keypoints",
    "from_video",
    "merge_sensitivity",
    "merge_sweep",
    "movement",
    "movement_results",
    "muscles",
    "reproduce",
    "sensitivity",
    "sweep",
]
