#!/usr/bin/env python3
"""OpenSim 4.6 checks of `sitstand analyze` on full-body recordings (issue 15).

1. Conventions, measured on the models themselves (gait10dof18musc, Rajagopal2016,
   RajagopalLaiUhlrich2023 from --models): the sign of each sagittal coordinate (body
   orientations in ground for poses differing in one coordinate), the foot flat at all-zero
   coordinates, and the head-arms-trunk centre of mass direction phi = P + w L + c fitted over
   pelvis tilt and lumbar flexion; w and c must equal sitstand's constants
   (crates/sitstand/src/recording/coordinates.rs, and for gait10dof18musc
   crates/sitstand/src/interop/gait10dof18musc.rs) to the printed digits.
2. The recording fixtures (tests/fixtures/recordings) regenerate byte for byte with
   make_recordings.py (so the committed files are what OpenSim writes).
3. A scaled model written by OpenSim (Rajagopal2016 scaled by ScaleTool's Model.scale, 58 kg):
   `sitstand analyze --model` reads its total mass and the thigh and shank lengths as OpenSim
   places the joint centres.
4. Ground reactions from OpenSim's InverseDynamicsSolver (the fixtures' legs_rise_grf.mot):
   `sitstand analyze --grf` leaves a residual below 1e-6 body weight; the file with 25 N added
   under the right foot (rewritten by OpenSim's STOFileAdapter) shows exactly that residual.

Usage: check_recordings.py --sitstand BIN --models DIR --fixtures DIR
"""

import argparse
import filecmp
import json
import math
import os
import re
import subprocess
import sys
import tempfile

import opensim as osim

from osim_bodies import body_pitch, hat_com_lean

osim.Logger.setLevelString("error")
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


class Failures:
    def __init__(self):
        self.messages = []

    def check(self, ok, message):
        if not ok:
            self.messages.append(message)
            print(f"  FAIL: {message}")
        return ok


def pitch(model, state, body):
    return math.degrees(body_pitch(model, state, body))


def zero(model, state):
    cs = model.getCoordinateSet()
    for i in range(cs.getSize()):
        cs.get(i).setValue(state, 0.0, False)
    model.realizePosition(state)


# Expected counter-clockwise pitch change (deg) of each body for +20 deg of a coordinate:
# (coordinate, body, sign per family) — knee: gait family +, Rajagopal family −.
SIGNS = [
    ("pelvis_tilt", "pelvis", {"gait": 1, "rajagopal": 1}),
    ("lumbar_extension", "torso", {"gait": 1, "rajagopal": 1}),
    ("hip_flexion_r", "femur_r", {"gait": 1, "rajagopal": 1}),
    ("knee_angle_r", "tibia_r", {"gait": 1, "rajagopal": -1}),
    ("ankle_angle_r", "calcn_r", {"gait": 1, "rajagopal": 1}),
]


def rust_constants():
    text = open(os.path.join(ROOT, "crates/sitstand/src/recording/coordinates.rs"), encoding="utf-8").read()
    out = {}
    for name, fam in (("GAIT_FAMILY", "gait"), ("RAJAGOPAL_FAMILY", "rajagopal")):
        block = text[text.index(f"pub const {name}"):]
        w = float(re.search(r"lumbar_weight: ([-0-9.]+)", block).group(1))
        m = re.search(r"offset_rad: ([-0-9.]+) \*", block.split("};")[0])
        if m is None:  # gait10dof18musc's constant lives beside its export (crate::interop)
            interop = open(os.path.join(ROOT, "crates/sitstand/src/interop/gait10dof18musc.rs"),
                           encoding="utf-8").read()
            m = re.search(r"pub const HAT_COM_LEAN_AT_ZERO_RAD: f64 = ([-0-9.]+) \*", interop)
        c = float(m.group(1))
        out[fam] = (w, c)
    return out


def check_conventions(models, failures):
    constants = rust_constants()
    sys.path.insert(0, HERE)
    import make_recordings
    for fam, (w, c) in constants.items():
        gen = make_recordings.FAMILIES[fam]
        failures.check((gen["w"], gen["c_deg"]) == (w, c),
                       f"make_recordings.py's {fam} constants {gen} differ from sitstand's ({w}, {c})")
    for name, fam in (("gait10dof18musc", "gait"), ("Rajagopal2016", "rajagopal"),
                      ("RajagopalLaiUhlrich2023", "rajagopal")):
        m = osim.Model(os.path.join(models, f"{name}.osim"))
        s = m.initSystem()
        cs = m.getCoordinateSet()
        for i in range(cs.getSize()):
            cs.get(i).setLocked(s, False)
        zero(m, s)
        base = {b: pitch(m, s, b) for _, b, _ in SIGNS}
        worst = 0.0
        for coord, body, sign in SIGNS:
            zero(m, s)
            cs.get(coord).setValue(s, math.radians(20), False)
            m.realizePosition(s)
            d = pitch(m, s, body) - base[body]
            failures.check(d * sign[fam] > 19.0, f"{name}: +20° of {coord} turns {body} by {d:.3f}°")
            worst = max(worst, abs(abs(d) - 20.0))
        zero(m, s)
        heel = m.getBodySet().get("calcn_r").getPositionInGround(s).get(1)
        toe = m.getBodySet().get("toes_r").getPositionInGround(s).get(1)
        failures.check(abs(heel - toe) < 0.005 and abs(base["calcn_r"]) < 0.01,
                       f"{name}: the foot is flat at zero coordinates")
        # HAT centre of mass direction.
        rows, leans = [], []
        for P in (0, 15, 30, 45):
            for L in (0, 15, 30, 45):
                zero(m, s)
                cs.get("pelvis_tilt").setValue(s, math.radians(-P), False)
                cs.get("lumbar_extension").setValue(s, math.radians(-L), False)
                m.realizePosition(s)
                rows.append((P, L))
                leans.append(math.degrees(hat_com_lean(m, s)))
        # Least squares for lean = c + a P + w L (normal equations, 3 x 3).
        import numpy as np
        a = np.array([[1.0, P, L] for P, L in rows])
        coef = np.linalg.lstsq(a, np.array(leans), rcond=None)[0]
        resid = float(np.max(np.abs(a @ coef - leans)))
        w_rust, c_rust = constants[fam]
        print(f"{name}: knee/ankle pitch per degree off by ≤ {worst / 20:.4f}; HAT centre of mass lean = "
              f"{coef[0]:.3f}° + {coef[1]:.4f} P + {coef[2]:.4f} L (residual {resid:.3f}°; sitstand: w {w_rust}, c {c_rust}°)")
        failures.check(abs(coef[1] - 1.0) < 1e-3, f"{name}: the HAT follows the pelvis one to one")
        failures.check(abs(coef[2] - w_rust) < 6e-4, f"{name}: w = {coef[2]:.4f} vs sitstand's {w_rust}")
        failures.check(abs(coef[0] - c_rust) < 6e-3, f"{name}: c = {coef[0]:.3f}° vs sitstand's {c_rust}°")
        failures.check(resid < 0.1, f"{name}: the linear HAT lean fits to {resid:.3f}°")


def check_fixtures(sitstand, models, fixtures, failures):
    with tempfile.TemporaryDirectory() as out:
        r = subprocess.run([sys.executable, os.path.join(HERE, "make_recordings.py"), "--sitstand", sitstand,
                            "--models", models, "--out", out], capture_output=True, text=True)
        if not failures.check(r.returncode == 0, f"make_recordings.py: {r.stderr.strip()}"):
            return
        print(r.stdout.strip())
        names = sorted(os.listdir(out))
        committed = sorted(f for f in os.listdir(fixtures) if not f.startswith("."))
        failures.check(names == committed, f"fixture files: {names} vs committed {committed}")
        for n in names:
            failures.check(filecmp.cmp(os.path.join(out, n), os.path.join(fixtures, n), shallow=False),
                           f"{n} differs from tests/fixtures/recordings/{n}: regenerate with make_recordings.py")
        print(f"  {len(names)} fixture files regenerate byte for byte")


def joint_centre(model, state, joint, child=True):
    j = model.getJointSet().get(joint)
    f = j.getChildFrame() if child else j.getParentFrame()
    p = f.getPositionInGround(state)
    return (p.get(0), p.get(1))


def check_scaled_model(sitstand, models, fixtures, failures):
    with tempfile.TemporaryDirectory() as work:
        m = osim.Model(os.path.join(models, "Rajagopal2016.osim"))
        s = m.initSystem()
        scales = osim.ScaleSet()
        for body, f in (("femur_r", 0.93), ("femur_l", 0.93), ("tibia_r", 0.9), ("tibia_l", 0.9)):
            sc = osim.Scale()
            sc.setSegmentName(body)
            sc.setScaleFactors(osim.Vec3(f, f, f))
            sc.setApply(True)
            scales.cloneAndAppend(sc)
        m.scale(s, scales, True, 58.0)
        path = os.path.join(work, "scaled.osim")
        m.printToXML(path)
        m = osim.Model(path)
        s = m.initSystem()
        mass = m.getTotalMass(s)
        hip = joint_centre(m, s, "hip_r")
        knee = joint_centre(m, s, "walker_knee_r")
        ankle = joint_centre(m, s, "ankle_r")
        thigh = math.dist(hip, knee)
        shank = math.dist(knee, ankle)
        out = os.path.join(work, "out")
        r = subprocess.run([sitstand, "analyze", "--motion", os.path.join(fixtures, "opencap.mot"), "--model", path,
                            "--trials", "0", "--no-figures", "--out", out], capture_output=True, text=True)
        if not failures.check(r.returncode == 0, f"analyze --model: {r.stderr.strip()}"):
            return
        body = json.load(open(os.path.join(out, "recording.json"), encoding="utf-8"))["body"]
        print(f"  scaled Rajagopal2016: OpenSim {mass:.4f} kg, thigh {thigh:.5f} m, shank {shank:.5f} m; "
              f"sitstand {body['mass_kg']:.4f} kg, {body['thigh_length_m']:.5f} m, {body['shank_length_m']:.5f} m")
        failures.check(abs(body["mass_kg"] - mass) < 1e-9, "scaled model: total mass")
        failures.check(abs(body["thigh_length_m"] - thigh) < 1e-6, "scaled model: thigh length")
        failures.check(abs(body["shank_length_m"] - shank) < 1e-6, "scaled model: shank length")


def check_residual(sitstand, fixtures, failures):
    with tempfile.TemporaryDirectory() as work:
        raw = os.path.join(work, "raw.toml")
        open(raw, "w").write("[analyze]\nlowpass_cutoff_hz = 0\n")
        grf = os.path.join(fixtures, "legs_rise_grf.mot")
        pushed = os.path.join(work, "pushed_grf.mot")
        t = osim.TimeSeriesTable(grf)
        col = t.updDependentColumn("ground_force_r_vy")
        px = t.updDependentColumn("ground_force_r_px")
        for i in range(t.getNumRows()):
            f, p = col[i], px[i]
            px[i] = (p * f + 25.0 * (p + 0.04)) / (f + 25.0)
            col[i] = f + 25.0
        osim.STOFileAdapter.write(t, pushed)
        results = {}
        for name, g in (("consistent", grf), ("pushed", pushed)):
            out = os.path.join(work, name)
            r = subprocess.run([sitstand, "analyze", "--motion", os.path.join(fixtures, "legs_rise.mot"), "--grf", g,
                                "--config", raw, "--trials", "0", "--no-figures", "--out", out],
                               capture_output=True, text=True)
            if not failures.check(r.returncode == 0, f"analyze --grf ({name}): {r.stderr.strip()}"):
                return
            legs = json.load(open(os.path.join(out, "rise_1", "movement.json"), encoding="utf-8"))["legs"]
            results[name] = [l["residual"]["summary"] for l in legs]
        c = results["consistent"]
        worst = max(x["max_force_body_weights"] for x in c)
        worst_m = max(x["max_moment_body_weight_heights"] for x in c)
        print(f"  OpenSim's ground reaction: residual ≤ {worst:.2e} body weight, moments ≤ {worst_m:.2e} BW·height")
        failures.check(worst < 1e-6 and worst_m < 1e-6, f"consistent ground reaction: residual {worst:.2e} BW")
        p = results["pushed"]
        failures.check(abs(p[0]["max_force_n"] - 25.0) < 1e-3, f"pushed: right residual {p[0]['max_force_n']} N")
        failures.check(p[1]["max_force_body_weights"] < 1e-6, "pushed: the left leg is untouched")
        print(f"  25 N more under the right foot: right residual {p[0]['max_force_n']:.6f} N, left {p[1]['max_force_n']:.2e} N")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sitstand", required=True)
    ap.add_argument("--models", required=True)
    ap.add_argument("--fixtures", required=True)
    args = ap.parse_args()
    failures = Failures()
    print("conventions:")
    check_conventions(args.models, failures)
    print("fixtures:")
    check_fixtures(args.sitstand, args.models, args.fixtures, failures)
    print("scaled model:")
    check_scaled_model(args.sitstand, args.models, args.fixtures, failures)
    print("ground reactions:")
    check_residual(args.sitstand, args.fixtures, failures)
    if failures.messages:
        print(f"{len(failures.messages)} recording check(s) failed")
        return 1
    print("all recording checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
