"""Installs the smallest set of packages ``sitstand.from_video`` needs (docs/video.md, "In
Python"), into the running interpreter's environment, with pip::

    python -m sitstand.install_video            # installs
    python -m sitstand.install_video --dry-run  # prints the pip commands

``pip install sitstand[video]`` installs MediaPipe 0.10.14 with every dependency it declares
(jax, jaxlib, matplotlib, opencv-contrib-python, sounddevice). Pose estimation through
``mediapipe.solutions.pose`` imports none of jax, jaxlib and sounddevice, and reads frames
with any OpenCV: this installs MediaPipe without its declared dependencies, then those it
imports, with the headless OpenCV (no GUI libraries, no libGL), and pandas again, so that pip
picks one that works with NumPy 1. It is the set the test suite runs ``from_video`` with
(tests/python/run.sh)."""

from __future__ import annotations

import subprocess
import sys
from typing import List

#: MediaPipe, installed without its declared dependencies.
MEDIAPIPE = "mediapipe==0.10.14"
#: What ``mediapipe.solutions.pose`` imports, and OpenCV without its GUI.
MINIMAL: List[str] = [
    "numpy<2",
    "protobuf>=4.25.3,<5",
    "absl-py",
    "attrs>=19.1.0",
    "flatbuffers>=2.0",
    "matplotlib",
    "opencv-python-headless",
]


#: sitstand's own requirement that depends on NumPy, resolved again beside ``numpy<2`` (a
#: pandas built for NumPy 2 only, installed with sitstand, would otherwise be left broken).
AGAIN: List[str] = ["pandas>=1.5"]


def commands() -> List[List[str]]:
    """The pip commands, for this interpreter."""
    pip = [sys.executable, "-m", "pip", "install"]
    return [pip + ["--no-deps", MEDIAPIPE], pip + MINIMAL + AGAIN]


def main(argv: List[str]) -> int:
    if not (3, 9) <= sys.version_info[:2] <= (3, 12):
        print(
            f"mediapipe 0.10.14 has wheels for CPython 3.9-3.12; this is {sys.version.split()[0]}",
            file=sys.stderr,
        )
        return 2
    for c in commands():
        print(" ".join(c), flush=True)
        if "--dry-run" not in argv:
            code = subprocess.call(c)
            if code:
                return code
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
