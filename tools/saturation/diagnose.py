"""Which muscle saturates, frame by frame, in a `sitstand analyze` result folder.

Reads recording.json, muscles.json and each rise's frames_{right,left}.csv and prints, per rise
and leg: the analysed and the unsolvable frames, the peak hip contact force in body weights (over
all frames, and over the solvable ones), and for unsolvable frames the joint angles, the
required moments (N m/kg), the unmet joint and moment, and each muscle at its force limit
(F >= 99.5 % of F_MAX) with its fibre-length ratio L~, the force-length factor
f_l = exp(-(L~ - 1)^2 / gamma) (gamma from --width, default 0.45, the literature preset), the
force-velocity factor f_v = F_MAX / (PCSA sigma strength f_l), F_MAX, and its moment arms there
(cm): the constants of muscles.json, or, when recording.json's muscle_model says "posture", r(theta)
from the moment-arm fits it names (data/muscles/*_moment_arms.json, each angle clamped to the fit
domain as sitstand does).

    python3 tools/saturation/diagnose.py OUT_FOLDER [--frames] [--width 0.45]

--frames prints every unsolvable frame (default: the first and the last of each leg).
Standard library only; it reads the files the CLI wrote (docs/deviations.md, "Moment arms for
recordings", was made with it).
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
REPO = Path(__file__).resolve().parents[2]


class Arms:
    """Moment arms (m) of the run: constants, or r(theta) from a moment-arm fits file."""

    def __init__(self, out, recording):
        self.const = {}
        for e in json.loads((out / "muscles.json").read_text())["muscles"]:
            self.const[e["muscle"]] = [e[f"moment_arm_{j}_m"] for j in JOINTS]
        model = recording.get("muscle_model") or {}
        self.fits = None
        if model.get("moment_arms") == "posture" and model.get("moment_arm_table"):
            path = Path(model["moment_arm_table"])
            path = path if path.is_absolute() else REPO / path
            self.fits = json.loads(path.read_text())

    def at(self, muscle, q):
        if self.fits is None:
            return self.const[muscle]
        dom = self.fits["fit"]["domain_rad"]
        qc = {j: min(max(q[i], dom[j][0]), dom[j][1]) for i, j in enumerate(JOINTS)}
        g = next(g for g in self.fits["groups"] if g["muscle"] == muscle)
        r = [0.0, 0.0, 0.0]
        for a in g["arms"]:
            x = [qc[j] for j in g["joints"]]
            c = a["coefficients"]
            if len(x) == 1:
                v = c[0] + c[1] * x[0] + c[2] * x[0] ** 2
            else:
                v = c[0] + c[1] * x[0] + c[2] * x[1] + c[3] * x[0] ** 2 + c[4] * x[1] ** 2 + c[5] * x[0] * x[1]
            r[JOINTS.index(a["joint"])] = v
        return r


def main(argv):
    if not argv or argv[0].startswith("-"):
        print(__doc__)
        return 2
    out = Path(argv[0])
    every = "--frames" in argv
    width = float(argv[argv.index("--width") + 1]) if "--width" in argv else 0.45
    rec = json.loads((out / "recording.json").read_text())
    muscles = json.loads((out / "muscles.json").read_text())
    sigma = muscles["specific_tension_n_per_cm2"]
    f0 = {e["muscle"]: e["max_isometric_force_n"] for e in muscles["muscles"]}
    arms = Arms(out, rec)
    mass = rec["body"]["mass_kg"]
    weight = mass * G
    print(f"muscle model: {(rec.get('muscle_model') or {}).get('moment_arms', 'constant')}; sigma {sigma} N/cm2; gamma {width}")
    for rise in rec["rises"]:
        folder = out / rise["folder"]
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
            shown = bad if every else (bad[:1] + bad[-1:] if len(bad) > 1 else bad)
            for r in shown:
                q = [math.radians(float(r[c])) for c in
                     ("hip_flexion_deg", "knee_flexion_deg", "ankle_dorsiflexion_deg")]
                ang = "/".join(f"{math.degrees(x):.0f}" for x in q)
                mom = "/".join(f"{float(r[c]) / mass:+.2f}" for c in
                               ("hip_extension_moment_nm", "knee_extension_moment_nm",
                                "ankle_plantarflexion_moment_nm"))
                sat = []
                for m in MUSCLES:
                    f, fmax = float(r[f"force_{m}_n"]), float(r[f"fmax_{m}_n"])
                    if fmax > 0 and f >= 0.995 * fmax:
                        lt = float(r[f"fibre_length_ratio_{m}"])
                        fl = math.exp(-(lt - 1.0) ** 2 / width)
                        fv = fmax / (f0[m] * fl) if f0[m] > 0 and fl > 0 else float("nan")
                        rm = arms.at(m, q)
                        a = " ".join(f"{j} {100 * v:+.1f}" for j, v in zip(JOINTS, rm) if v != 0.0)
                        sat.append(f"{m} L~ {lt:.2f} f_l {fl:.2f} f_v {fv:.2f} F_MAX {fmax:.0f} N r(cm) {a}")
                print(f"    t {float(r['time_s']):.2f} s, hip/knee/ankle {ang} deg, moments {mom} N m/kg, "
                      f"unmet {r['unmet_joint']} {float(r['unmet_moment_nm'] or 0):+.1f} N m; at the limit: "
                      + ("; ".join(sat) or "none"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
