"""Speed of `sitstand.from_video` (BENCHMARKS.md; needs the video extra and ../shared/data):

    tests/python/run.sh --co -q >/dev/null   # builds and installs the wheel (target/py-wheel-venv)
    target/py-wheel-venv/bin/python tests/python/bench_video.py [ROUNDS]

Pose estimation (decoding and BlazePose on every frame, sampled at ≤ 30 Hz) and the analysis of
the keypoints, timed apart, on the given side video, with the full model (model_complexity=1,
the one mediapipe 0.10.14's wheel ships). Prints the median, min and max frames/s, and the load
average before and after (the machine may be shared)."""

import os
import statistics
import sys
import time
from pathlib import Path

import sitstand
from sitstand import _video

REPO = Path(__file__).resolve().parents[2]
VIDEO = REPO.parent / "shared" / "data" / "videos" / "side_5xsts" / "five_times_sit_to_stand_left_side.mp4"
ROUNDS = int(sys.argv[1]) if len(sys.argv) > 1 else 3


def main():
    if not VIDEO.is_file():
        print(f"{VIDEO.parent} absent: nothing to measure")
        return
    print(f"{VIDEO.name}; {os.cpu_count()} cores; load average {os.getloadavg()[0]:.2f} before")
    pose = {1: []}
    analysis = []
    frames = None
    for _ in range(ROUNDS):
        for complexity in (1,):
            t0 = time.perf_counter()
            k = _video.pose_keypoints(VIDEO, model_complexity=complexity)
            t1 = time.perf_counter()
            pose[complexity].append(len(k) / (t1 - t0))
            frames = (len(k), int(k["left_hip_x_px"].notna().sum()))
            if complexity == 1:
                t2 = time.perf_counter()
                a = sitstand.analyze_keypoints(k, trials=0)
                analysis.append(time.perf_counter() - t2)
                rises = a.rises["repetition"].nunique()
    print(f"frames read {frames[0]}, a person in {frames[1]}; rises {rises}")
    for complexity, name in ((1, "full"),):
        xs = pose[complexity]
        print(
            f"pose, {name} (model_complexity={complexity}): {statistics.median(xs):.1f} frames/s "
            f"[{min(xs):.1f}, {max(xs):.1f}] over {len(xs)} rounds"
        )
    print(
        f"analysis of the keypoints (trials=0): {statistics.median(analysis):.2f} s "
        f"[{min(analysis):.2f}, {max(analysis):.2f}]"
    )
    print(f"load average {os.getloadavg()[0]:.2f} after")


if __name__ == "__main__":
    main()
