#!/usr/bin/env python3
"""sitstand's reading of the given oblique video beside its marker mocap, and beside OpenCap-
monocular's and WHAM's estimates from the same video (../shared/data/videos/opencap_lab_oblique_5sts).

    python3 tools/video/oblique_check.py KINEMATICS_CSV [RECORDING_JSON]

KINEMATICS_CSV is the kinematics.csv that `sitstand analyze KEYPOINTS` wrote for the video's
keypoints (from `sitstand.from_video`, or the browser's "download keypoints"). Printed: each
source's rise times (the hip's height crossing the midpoint between seated and standing, as the
data's README defines them from the pelvis) and its hip and knee flexion when seated and standing
(medians over the frames below 10 % and above 90 % of the rise), with the error against the mocap.
Joint angles of the JSON bodies are the sagittal (Z) rotation of the child body relative to the
parent (body rotations are Euler XYZ, radians, Y up). With RECORDING_JSON (the same run's
recording.json) each source's hip and knee flexion at sitstand's seat-off times are printed too,
beside the mocap's at those instants. Standard library only.
"""
import csv
import json
import math
import statistics
import sys
from pathlib import Path

DATA = Path(__file__).resolve().parents[2] / "../shared/data/videos/opencap_lab_oblique_5sts"


def matrix(e):
    """Rotation matrix of Euler XYZ angles (R = Rx Ry Rz)."""
    a, b, c = e
    ca, sa, cb, sb, cc, sc = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(c), math.sin(c)
    rx = [[1, 0, 0], [0, ca, -sa], [0, sa, ca]]
    ry = [[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]]
    rz = [[cc, -sc, 0], [sc, cc, 0], [0, 0, 1]]
    mul = lambda p, q: [[sum(p[i][k] * q[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return mul(mul(rx, ry), rz)


def flexion(parent, child):
    """Sagittal rotation (deg) of child relative to parent: about the parent's Z."""
    p, c = matrix(parent), matrix(child)
    rel = [[sum(p[k][i] * c[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return math.degrees(math.atan2(rel[1][0], rel[0][0]))


def from_json(name, side):
    d = json.loads((DATA / name).read_text())
    b = d["bodies"]
    hip = [flexion(p, f) for p, f in zip(b["pelvis"]["rotation"], b[f"femur_{side}"]["rotation"])]
    knee = [-flexion(f, t) for f, t in zip(b[f"femur_{side}"]["rotation"], b[f"tibia_{side}"]["rotation"])]
    height = [t[1] for t in b["pelvis"]["translation"]]
    return d["time"], height, hip, knee


def from_sitstand(path, side):
    rows = list(csv.DictReader(open(path)))
    t = [float(r["time_s"]) for r in rows]
    g = lambda k: [float(r[f"{side}_{k}"]) for r in rows]
    return t, g("hip_height_m"), g("hip_flexion_deg"), g("knee_flexion_deg")


def summary(t, height, hip, knee):
    lo, hi = statistics.quantiles(height, n=20)[0], statistics.quantiles(height, n=20)[-1]
    mid = 0.5 * (lo + hi)
    rises = [t[i] for i in range(1, len(t)) if height[i - 1] < mid <= height[i]]
    seated = [i for i, h in enumerate(height) if h < lo + 0.1 * (hi - lo)]
    standing = [i for i, h in enumerate(height) if h > hi - 0.1 * (hi - lo)]
    med = lambda v, idx: statistics.median(v[i] for i in idx)
    return rises, [med(hip, seated), med(knee, seated), med(hip, standing), med(knee, standing)]


def main():
    if not DATA.is_dir():
        print(f"skipped: no {DATA}")
        return
    side = "l"
    sources = {
        "mocap": from_json("sample_mocap.json", side),
        "OpenCap monocular": from_json("sample_mono.json", side),
        "WHAM": from_json("sample_wham.json", side),
    }
    if len(sys.argv) > 1:
        sources["sitstand (2-D keypoints)"] = from_sitstand(sys.argv[1], "left")
    ref_rises, ref = summary(*sources["mocap"])
    print("source | rises (s) | rise-time error (s, mean abs) | hip seated / knee seated / hip standing / knee standing (deg) | errors vs mocap (deg)")
    for name, s in sources.items():
        rises, angles = summary(*s)
        paired = [min(rises, key=lambda r: abs(r - x)) - x for x in ref_rises] if rises else []
        err = statistics.mean(abs(e) for e in paired) if paired else float("nan")
        print(
            f"{name} | {len(rises)}: {', '.join(f'{r:.2f}' for r in rises)} | {err:.2f} | "
            + " / ".join(f"{a:.0f}" for a in angles)
            + " | "
            + " / ".join(f"{a - b:+.0f}" for a, b in zip(angles, ref))
        )
    if len(sys.argv) > 2:
        seat_off_table(sources, sys.argv[2])


def at(t, values, when):
    """values at the sample nearest each time of `when`."""
    return [values[min(range(len(t)), key=lambda i: abs(t[i] - w))] for w in when]


def seat_off_table(sources, recording_json):
    seat_offs = [r["seat_off_s"] for r in json.loads(Path(recording_json).read_text())["rises"]]
    print()
    print("at sitstand's seat-off times " + ", ".join(f"{s:.2f}" for s in seat_offs) + " s: hip / knee flexion (deg), error vs mocap (mean abs)")
    ref = sources["mocap"]
    ref_hip, ref_knee = at(ref[0], ref[2], seat_offs), at(ref[0], ref[3], seat_offs)
    for name, s in sources.items():
        hip, knee = at(s[0], s[2], seat_offs), at(s[0], s[3], seat_offs)
        e_hip = statistics.mean(abs(a - b) for a, b in zip(hip, ref_hip))
        e_knee = statistics.mean(abs(a - b) for a, b in zip(knee, ref_knee))
        print(
            f"{name} | hip " + ", ".join(f"{h:.0f}" for h in hip) + " | knee " + ", ".join(f"{k:.0f}" for k in knee)
            + f" | error hip {e_hip:.1f}, knee {e_knee:.1f}"
        )


if __name__ == "__main__":
    main()
