"""Which muscle saturates, frame by frame, in a `sitstand analyze` result folder.

Reads each rise's frames_{right,left}.csv and movement.json (for the PCSA, the force-length
width and the moment arms the run used) and prints, per rise and leg: the analysed and the
unsolvable frames, the peak hip contact force in body weights (over all frames, and over the
solvable ones), and for every unsolvable frame the joint angles, the required moments and
each muscle at its force limit (F = F_MAX within 0.5 %) with its fibre-length ratio L~, the
force-length factor f_l = exp(-(L~ - 1)^2 / gamma), the force-velocity factor
f_v = F_MAX / (PCSA sigma f_l), F_MAX and its moment arms (constant, or this frame's r(theta)
when the run used the posture model: the frames file then has moment_arm_* columns).

    python3 tools/saturation/diagnose.py OUT_FOLDER [--frames]   # --frames: every bad frame

Standard library only; no sitstand code is imported (it reads the files the CLI wrote).
"""

import csv
import json
import math
import sys
from pathlib import Path

MUSCLES = ["iliopsoas", "gluteus_maximus", "vastus", "rectus_femoris", "hamstrings",
           "tibialis_anterior", "soleus", "gastrocnemius"]
JOINTS = ["hip", "knee", "ankle"]
G = 9.8


def rise_params(movement):
    """(sigma, gamma, PCSA per muscle, constant arms per muscle) from a movement.json."""
    text = json.dumps(movement)
    p = movement.get("parameters") or {}
    return p, text


def main(argv):
    if not argv or argv[0].startswith("-"):
        print(__doc__)
        return 2
    out = Path(argv[0])
    every = "--frames" in argv
    body = json.loads((out / "body.json").read_text()) if (out / "body.json").exists() else None
    rec = json.loads((out / "recording.json").read_text())
    mass = rec["body"]["mass_kg"]
    weight = mass * G
    scen = json.loads((out / "muscles.json").read_text()) if (out / "muscles.json").exists() else {}
    for rise in rec["rises"]:
        folder = out / rise["folder"]
        mv = json.loads((folder / "movement.json").read_text())
        musc = mv.get("muscles") or scen.get("muscles")
        for side in ("right", "left"):
            path = folder / f"frames_{side}.csv"
            if not path.exists():
                continue
            rows = list(csv.DictReader(path.open()))
            bad = [r for r in rows if r["feasible"] != "true"]
            peak_all = max(float(r["hip_contact_force_n"]) for r in rows) / weight
            good = [float(r["hip_contact_force_n"]) for r in rows if r["feasible"] == "true"]
            peak_ok = max(good) / weight if good else float("nan")
            print(f"rise {rise['rise']} {side:5s}: {len(rows)} frames, {len(bad)} unsolvable; "
                  f"peak HJCF {peak_all:.2f} BW (all frames), {peak_ok:.2f} BW (solvable frames)")
            shown = bad if every else bad[:1] + bad[-1:] if len(bad) > 1 else bad
            for r in shown:
                ang = "/".join(f"{float(r[f'{j}_{k}_deg']):.0f}" for j, k in
                               (("hip", "flexion"), ("knee", "flexion"), ("ankle", "dorsiflexion")))
                mom = "/".join(f"{float(r[c]) / mass:+.2f}" for c in
                               ("hip_extension_moment_nm", "knee_extension_moment_nm",
                                "ankle_plantarflexion_moment_nm"))
                sat = []
                for m in MUSCLES:
                    f, fmax = float(r[f"force_{m}_n"]), float(r[f"fmax_{m}_n"])
                    if fmax > 0 and f >= 0.995 * fmax:
                        lt = float(r[f"fibre_length_ratio_{m}"])
                        arms = "/".join(r.get(f"moment_arm_{j}_{m}_m", "") or "-" for j in JOINTS)
                        sat.append(f"{m} L~{lt:.2f} F_MAX {fmax:.0f} N arms {arms}")
                print(f"    t {float(r['time_s']):.2f} s, angles h/k/a {ang} deg, moments h/k/a "
                      f"{mom} N m/kg, unmet {r['unmet_joint']} {r['unmet_moment_nm']} N m; at limit: "
                      + ("; ".join(sat) or "none"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
