#!/usr/bin/env python3
"""Writes the full-body recording fixtures of `sitstand analyze` with OpenSim 4.6 itself.

A recording here is sitstand's own sit-to-stand movement (the paper's cosine from a seat-off
posture to standing, for sitstand's body) placed on a full-body OpenSim model's coordinates, with
pelvis tilt and lumbar flexion added, embedded between a seated phase and a standing phase, and
repeated:

    seated 0.3 s | per repetition: trunk leans forward 0.5 s (legs still, the seat unloading) |
    seat-off, rise (cosine, 1.55 s) | standing 0.4 s | sitting down (the rise reversed, 1.55 s) |
    leaning back 0.5 s | seated 0.3 s (moving to the next repetition's seated posture).

Two repetitions, each from its own seat-off posture; the left leg's posture differs from the
right's (hip further behind its ankle), the trunk is shared. 100 Hz.

Placement on a model (signs verified here in OpenSim, see check_conventions.py): the HAT lean
phi of sitstand's movement is the direction of the model's head-arms-trunk centre of mass from the
hips, phi = P + w L + c (P pelvis forward tilt = -pelvis_tilt, L lumbar flexion =
-lumbar_extension, w and c the model family's constants); the fixture splits it as L = 0.6 phi,
P = phi - w L - c. Thigh: hip_flexion = alpha + P; knee flexion alpha + beta (knee_angle = -flexion
in gait10dof18musc/gait2392, +flexion in Rajagopal models); ankle_angle = beta (foot flat);
pelvis_tx/pelvis_ty keep the right calcaneus where it is in the model's default pose. Every
frame is checked in OpenSim: the bodies' sagittal orientations and the HAT centre of mass's
direction are those intended (max deviations printed and written to truth.json).

Files (--out DIR):
  gait10dof18musc.mot              legacy Storage header, degrees (gait10dof18musc.osim)
  gait2392.mot                     gait10dof18musc's kinematics under gait2392's 23 coordinate
                                   names (out-of-plane ones zero; no gait2392.osim is at hand)
  rajagopal2016.mot                TimeSeriesTable version-3 header, degrees (Rajagopal2016.osim)
  rajagopal_lai_uhlrich2023.mot    legacy header, degrees (RajagopalLaiUhlrich2023.osim)
  opencap.mot                      OpenCap's layout: legacy header, radians, no wrist or
                                   knee_angle_beta columns (RajagopalLaiUhlrich2023.osim)
  legs_rise.mot, legs_rise_grf.mot the rise alone on sitstand's exported model (legs only; version-3
                                   header, full precision), and
                                   the ground reaction under each foot from OpenSim's
                                   InverseDynamicsSolver at the exact (analytic) accelerations,
                                   feet freed by planar joints
  legs_timeline.mot, legs_timeline_grf.mot
                                   one repetition on sitstand's model; the feet's reaction minus
                                   the seat's share before seat-off (the seat unloads linearly
                                   during the forward lean)
  truth.json                       seat-off and end-of-rise times, postures, check figures

Usage: make_recordings.py --sitstand BIN --models DIR --out DIR
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import opensim as osim

from osim_bodies import body_pitch, hat_com_lean

osim.Logger.setLevelString("error")

RATE_HZ = 100.0
RISE_S = 1.55
SIT_S, LEAN_S, STAND_S = 0.3, 0.5, 0.4
LEAN_BACK_DEG = 20.0
LUMBAR_SHARE = 0.6
# (right hip cm behind the ankle, left hip cm, trunk deg) per repetition.
REPETITIONS = [(16.0, 19.0, 17.0), (14.0, 17.0, 30.0)]
# HAT centre-of-mass direction constants (w, c deg) per family: check_conventions.py measures them.
FAMILIES = {
    "gait": {"w": 0.66, "c_deg": -7.04},
    "rajagopal": {"w": 0.5879, "c_deg": -9.02},
}


def cosine(t, duration):
    """(s, s', s'') of the paper's profile s = (1 + cos(pi t / T)) / 2."""
    w = math.pi / duration
    return 0.5 * (1 + math.cos(w * t)), -0.5 * w * math.sin(w * t), -0.5 * w * w * math.cos(w * t)


def seat_off_angles(sitstand, hip_x_cm, trunk_deg, tmp):
    """sitstand's seat-off hip, knee, ankle angles (rad) and its exported model, via the binary."""
    out = os.path.join(tmp, f"export_{hip_x_cm}_{trunk_deg}")
    subprocess.run(
        [sitstand, "export-opensim", "--hip-x-cm", str(hip_x_cm), "--trunk-deg", str(trunk_deg),
         "--time-step-s", "0.01", "--out", out],
        check=True, capture_output=True)
    table = osim.TimeSeriesTable(os.path.join(out, "motion.mot"))
    row = table.getRowAtIndex(0)
    labels = list(table.getColumnLabels())
    q = [math.radians(row[labels.index(c)]) for c in ("hip_flexion_r", "knee_angle_r", "ankle_angle_r")]
    return (q[0], -q[1], q[2]), os.path.join(out, "model.osim")


class Segments:
    """Segment angles of sitstand's movement at one instant, each as (value, rate, acceleration):
    phi (HAT lean), alpha_s (thigh), beta_s (shank), s = r, l; rad, rad/s, rad/s^2."""

    def __init__(self, phi, alpha_r, beta_r, alpha_l, beta_l):
        self.phi, self.alpha_r, self.beta_r, self.alpha_l, self.beta_l = phi, alpha_r, beta_r, alpha_l, beta_l


def lean_of(q):
    """(phi, alpha, beta) of sitstand joint angles (hip, knee, ankle): phi = h - k + a,
    alpha = k - a, beta = a."""
    h, k, a = q
    return h - k + a, k - a, a


def profile(values, s):
    """Segments of seat-off segment angles `values` scaled by a profile s = (s, s', s'')."""
    return Segments(*[(v * s[0], v * s[1], v * s[2]) for v in values])


def min_jerk(t, duration):
    """(u, u', u'') of the minimum-jerk ramp u = 10 r^3 - 15 r^4 + 6 r^5, r = t / T, from 0 to 1
    with zero speed and acceleration at both ends."""
    r = min(max(t / duration, 0.0), 1.0)
    return (10 * r**3 - 15 * r**4 + 6 * r**5,
            (30 * r**2 - 60 * r**3 + 30 * r**4) / duration,
            (60 * r - 180 * r**2 + 120 * r**3) / duration**2)


def ramp(a, b, u):
    """Segments moving from seat-off values a to b along a ramp u = (u, u', u'')."""
    return Segments(*[(x + (y - x) * u[0], (y - x) * u[1], (y - x) * u[2]) for x, y in zip(a, b)])


def timeline(postures):
    """Frames (time, Segments, seat share in [0, 1]) and the truth of each repetition.

    Seated phases hold the seat-off legs with the trunk LEAN_BACK_DEG more upright; the forward
    lean and the lean back are minimum-jerk ramps (no speed or acceleration at either end), so
    at seat-off only the paper's own start of the cosine changes the accelerations; between
    repetitions the seated posture moves to the next one along a minimum-jerk ramp."""
    phases, truth = [], []
    back = math.radians(LEAN_BACK_DEG)
    seated_of = []
    for k, (q_r, q_l, names) in enumerate(postures):
        phi_so, a_r, b_r = lean_of(q_r)
        _, a_l, b_l = lean_of(q_l)
        so = (phi_so, a_r, b_r, a_l, b_l)
        seated = (phi_so - back,) + so[1:]
        seated_of.append(seated)

        def sit(t, seated=seated):
            return ramp(seated, seated, (0.0, 0.0, 0.0)), 1.0

        def lean(t, so=so, seated=seated):
            return ramp(seated, so, min_jerk(t, LEAN_S)), 1.0 - t / LEAN_S

        def rise(t, so=so):
            return profile(so, cosine(t, RISE_S)), 0.0

        def stand(t, so=so):
            return profile(so, (0.0, 0.0, 0.0)), 0.0

        def sit_down(t, so=so):
            s, sd, sdd = cosine(t, RISE_S)
            return profile(so, (1.0 - s, -sd, -sdd)), 0.0

        def lean_back(t, so=so, seated=seated):
            return ramp(so, seated, min_jerk(t, LEAN_S)), t / LEAN_S

        if k == 0:
            phases.append((SIT_S, sit))
        else:
            def shift(t, a=seated_of[k - 1], b=seated):
                return ramp(a, b, min_jerk(t, SIT_S)), 1.0
            phases.append((SIT_S, shift))
        phases += [(LEAN_S, lean), (RISE_S, rise), (STAND_S, stand), (RISE_S, sit_down),
                   (LEAN_S, lean_back)]
        truth.append({"repetition": k + 1, **names})
    phases.append((SIT_S, sit))
    # Frame i at i / RATE_HZ; a phase owns [start, start + duration), the last one its end too.
    bounds, t = [], 0.0
    for d, f in phases:
        bounds.append((t, d, f))
        t += d
    frames = []
    for i in range(int(round(t * RATE_HZ)) + 1):
        time = i / RATE_HZ
        for j, (start, d, f) in enumerate(bounds):
            if time < start + d - 1e-9 or j == len(bounds) - 1:
                seg, share = f(min(max(time - start, 0.0), d))
                break
        frames.append((time, seg, share))
    k = 0
    for start, d, f in bounds:
        if f.__name__ == "rise":
            truth[k]["seat_off_s"] = round(start, 9)
            truth[k]["end_of_rise_s"] = round(start + d, 9)
            k += 1
    return frames, truth


def family_of(model_name):
    return "rajagopal" if model_name.startswith("Rajagopal") else "gait"


def coordinates(seg, family, knee_sign):
    """Model coordinate values (rad), speeds and accelerations of a frame's segment angles."""
    fam = FAMILIES[family]
    w, c = fam["w"], math.radians(fam["c_deg"])
    L = tuple(LUMBAR_SHARE * x for x in seg.phi)
    P = (seg.phi[0] - w * L[0] - c, seg.phi[1] - w * L[1], seg.phi[2] - w * L[2])
    out = {"pelvis_tilt": tuple(-x for x in P), "lumbar_extension": tuple(-x for x in L)}
    for side, a, b in (("r", seg.alpha_r, seg.beta_r), ("l", seg.alpha_l, seg.beta_l)):
        out[f"hip_flexion_{side}"] = tuple(a[i] + P[i] for i in range(3))
        out[f"knee_angle_{side}"] = tuple(knee_sign * (a[i] + b[i]) for i in range(3))
        out[f"ankle_angle_{side}"] = b
    return out, P, L


def place_on_model(model_path, frames, knee_sign, extra_zero):
    """Coordinate rows (rad/m) of every frame on a model, with pelvis_tx/ty keeping the right
    calcaneus still, and the worst deviations of OpenSim's body orientations from the intent."""
    model = osim.Model(model_path)
    state = model.initSystem()
    cs = model.getCoordinateSet()
    names = [cs.get(i).getName() for i in range(cs.getSize())]
    for i in range(cs.getSize()):
        cs.get(i).setLocked(state, False)
    model.realizePosition(state)
    calcn = model.getBodySet().get("calcn_r")
    home = calcn.getPositionInGround(state)
    home = (home.get(0), home.get(1))
    ty0 = cs.get("pelvis_ty").getValue(state)
    family = family_of(os.path.basename(model_path))
    worst = {"pelvis": 0.0, "torso": 0.0, "femur": 0.0, "tibia": 0.0, "calcn": 0.0, "hat_com": 0.0}
    rows = []
    for time, seg, _ in frames:
        values, P, L = coordinates(seg, family, knee_sign)
        for n in names:
            cs.get(n).setValue(state, 0.0, False)
        for n, v in values.items():
            cs.get(n).setValue(state, v[0], False)
        if "knee_angle_r_beta" in names:
            for s in ("r", "l"):
                cs.get(f"knee_angle_{s}_beta").setValue(state, values[f"knee_angle_{s}"][0], False)
        cs.get("pelvis_ty").setValue(state, ty0, False)
        model.realizePosition(state)
        p = calcn.getPositionInGround(state)
        tx, ty = home[0] - p.get(0), ty0 + home[1] - p.get(1)
        cs.get("pelvis_tx").setValue(state, tx, False)
        cs.get("pelvis_ty").setValue(state, ty, False)
        model.realizePosition(state)
        intent = {
            "pelvis": -P[0], "torso": -(P[0] + L[0]), "femur": seg.alpha_r[0],
            "tibia": -seg.beta_r[0], "calcn": 0.0, "hat_com": seg.phi[0],
        }
        got = {
            "pelvis": body_pitch(model, state, "pelvis"), "torso": body_pitch(model, state, "torso"),
            "femur": body_pitch(model, state, "femur_r"), "tibia": body_pitch(model, state, "tibia_r"),
            "calcn": body_pitch(model, state, "calcn_r"), "hat_com": hat_com_lean(model, state),
        }
        for k in worst:
            worst[k] = max(worst[k], abs(math.degrees(got[k] - intent[k])))
        row = {n: cs.get(n).getValue(state) for n in names}
        for n in extra_zero:
            row[n] = 0.0
        rows.append((time, row))
    return rows, worst


def write_table(path, labels, rows, degrees, legacy):
    """Writes rows with OpenSim's own writers: TimeSeriesTable + STOFileAdapter (version 3), or
    that file rewritten by Storage.printToFile (legacy version-1 header)."""
    table = osim.TimeSeriesTable()
    table.setColumnLabels(labels)
    for time, values in rows:
        table.appendRow(time, osim.RowVector([values[i] for i in range(len(labels))]))
    table.addTableMetaDataString("inDegrees", "yes" if degrees else "no")
    if not legacy:
        osim.STOFileAdapter.write(table, path)
        return
    with tempfile.TemporaryDirectory() as tmp:
        v3 = os.path.join(tmp, "v3.sto")
        osim.STOFileAdapter.write(table, v3)
        storage = osim.Storage(v3)
        storage.setName("Coordinates")
        storage.printToFile(path, "w")


def write_motion(path, rows, keep, degrees, legacy, rename=None):
    labels = [n for n in keep]
    out = []
    for time, row in rows:
        vals = []
        for n in labels:
            v = row[n]
            is_rotation = not n.endswith(("_tx", "_ty", "_tz"))
            vals.append(math.degrees(v) if degrees and is_rotation else v)
        out.append((time, vals))
    write_table(path, [rename.get(n, n) if rename else n for n in labels], out, degrees, legacy)


# ---- sitstand's own (legs-only) model: motion and ground reaction --------------------------


def free_the_feet(model_path, out_path):
    """sitstand's exported model with each foot's weld to ground replaced by a planar joint (the
    same frames), so that inverse dynamics gives the ground's force and moment on each foot."""
    model = osim.Model(model_path)
    for side in ("r", "l"):
        weld = model.getJointSet().get(f"ground_foot_{side}")
        parent = osim.PhysicalOffsetFrame.safeDownCast(weld.getParentFrame())
        child = osim.PhysicalOffsetFrame.safeDownCast(weld.getChildFrame())
        foot = model.getBodySet().get(f"foot_{side}")
        planar = osim.PlanarJoint(
            f"free_foot_{side}", model.getGround(), parent.get_translation(), parent.get_orientation(),
            foot, child.get_translation(), child.get_orientation())
        for i, c in enumerate(("rz", "tx", "ty")):
            planar.upd_coordinates(i).setName(f"foot_{side}_{c}")
        model.getJointSet().remove(weld)
        model.addJoint(planar)
    model.finalizeConnections()
    model.printToXML(out_path)
    return out_path


def grf_rows(model_path, frames, seat_share_n):
    """Ground reaction rows (per foot: force, centre of pressure on the floor, zero torque) of the
    legs model at every frame, from InverseDynamicsSolver with exact accelerations; the seat's
    share (seat_share_n x the frame's share, N per foot) is removed before seat-off."""
    model = osim.Model(model_path)
    state = model.initSystem()
    names = model.getCoordinateNamesInMultibodyTreeOrder()
    order = [names.getElt(i) for i in range(names.size())]
    cs = model.getCoordinateSet()
    solver = osim.InverseDynamicsSolver(model)
    ankle_y = {}
    for side in ("r", "l"):
        j = model.getJointSet().get(f"free_foot_{side}")
        ankle_y[side] = osim.PhysicalOffsetFrame.safeDownCast(j.getParentFrame()).get_translation().get(1)
        ankle_z = osim.PhysicalOffsetFrame.safeDownCast(j.getParentFrame()).get_translation().get(2)
        ankle_y[side + "z"] = ankle_z
    rows = []
    for time, seg, share in frames:
        q, u, a = {}, {}, {}
        for side, al, be in (("r", seg.alpha_r, seg.beta_r), ("l", seg.alpha_l, seg.beta_l)):
            hip = tuple(seg.phi[i] + al[i] for i in range(3))
            knee = tuple(al[i] + be[i] for i in range(3))
            for name, v in ((f"hip_flexion_{side}", hip), (f"knee_angle_{side}", tuple(-x for x in knee)),
                            (f"ankle_angle_{side}", be)):
                q[name], u[name], a[name] = v
        for n in order:
            cs.get(n).setValue(state, q.get(n, 0.0), False)
            cs.get(n).setSpeedValue(state, u.get(n, 0.0))
        model.realizeVelocity(state)
        udot = osim.Vector(len(order), 0.0)
        for i, n in enumerate(order):
            udot.set(i, a.get(n, 0.0))
        tau = solver.solve(state, udot)
        gen = {n: tau.get(i) for i, n in enumerate(order)}
        row = {}
        for side in ("r", "l"):
            fx, fy, mz = gen[f"foot_{side}_tx"], gen[f"foot_{side}_ty"], gen[f"foot_{side}_rz"]
            fy_feet = fy - seat_share_n * share
            # Moment about the ankle (the joint origin, height ankle_y) of the whole reaction, put
            # on the floor at p_x: M = p_x F_y + ankle_y F_x.
            px = (mz - ankle_y[side] * fx) / fy
            row.update({
                f"ground_force_{side}_vx": fx, f"ground_force_{side}_vy": fy_feet, f"ground_force_{side}_vz": 0.0,
                f"ground_force_{side}_px": px, f"ground_force_{side}_py": 0.0,
                f"ground_force_{side}_pz": ankle_y[side + "z"],
                f"ground_torque_{side}_x": 0.0, f"ground_torque_{side}_y": 0.0, f"ground_torque_{side}_z": 0.0,
            })
        rows.append((time, row))
    return rows


GRF_LABELS = [f"ground_{k}_{s}_{c}" for s in ("r", "l") for k, cs in
              (("force", ("vx", "vy", "vz", "px", "py", "pz")), ("torque", ("x", "y", "z"))) for c in cs]


def legs_motion_rows(frames):
    rows = []
    for time, seg, _ in frames:
        row = {}
        for side, al, be in (("r", seg.alpha_r, seg.beta_r), ("l", seg.alpha_l, seg.beta_l)):
            row[f"hip_flexion_{side}"] = seg.phi[0] + al[0]
            row[f"knee_angle_{side}"] = -(al[0] + be[0])
            row[f"ankle_angle_{side}"] = be[0]
        rows.append((time, row))
    return rows


LEGS = [f"{c}_{s}" for s in ("r", "l") for c in ("hip_flexion", "knee_angle", "ankle_angle")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sitstand", required=True)
    ap.add_argument("--models", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    truth = {"rate_hz": RATE_HZ, "rise_duration_s": RISE_S, "lumbar_share": LUMBAR_SHARE,
             "families": FAMILIES, "files": {}}
    with tempfile.TemporaryDirectory() as tmp:
        postures, legs_model = [], None
        for hr, hl, trunk in REPETITIONS:
            q_r, model_r = seat_off_angles(args.sitstand, hr, trunk, tmp)
            q_l, _ = seat_off_angles(args.sitstand, hl, trunk, tmp)
            legs_model = legs_model or model_r
            postures.append((q_r, q_l, {"right": {"hip_x_cm": hr, "trunk_deg": trunk},
                                         "left": {"hip_x_cm": hl, "trunk_deg": trunk}}))

        def model(name):
            return os.path.join(args.models, f"{name}.osim")

        def record(out, reps, worst=None, **extra):
            truth["files"][out] = {"repetitions": reps, **extra}
            if worst is not None:
                truth["files"][out]["placement_worst_deg"] = worst

        g10 = ["pelvis_tilt", "pelvis_tx", "pelvis_ty", "hip_flexion_r", "knee_angle_r",
               "ankle_angle_r", "hip_flexion_l", "knee_angle_l", "ankle_angle_l", "lumbar_extension"]
        g2392 = ["pelvis_tilt", "pelvis_list", "pelvis_rotation", "pelvis_tx", "pelvis_ty", "pelvis_tz"]
        for side in ("r", "l"):
            g2392 += [f"hip_flexion_{side}", f"hip_adduction_{side}", f"hip_rotation_{side}",
                      f"knee_angle_{side}", f"ankle_angle_{side}", f"subtalar_angle_{side}",
                      f"mtp_angle_{side}"]
        g2392 += ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
        # (file, model, knee sign, repetitions, columns (None: the model's), legacy, degrees)
        full_body = [
            ("gait10dof18musc.mot", "gait10dof18musc", -1.0, 2, g10, True, True),
            ("gait2392.mot", "gait10dof18musc", -1.0, 1, g2392, True, True),
            ("rajagopal2016.mot", "Rajagopal2016", 1.0, 1, None, False, True),
            ("rajagopal_lai_uhlrich2023.mot", "RajagopalLaiUhlrich2023", 1.0, 1, None, True, True),
            ("opencap.mot", "RajagopalLaiUhlrich2023", 1.0, 2, "opencap", True, False),
        ]
        for out, name, knee_sign, n, cols, legacy, degrees in full_body:
            frames, reps = timeline(postures[:n])
            m = osim.Model(model(name))
            own = [m.getCoordinateSet().get(i).getName() for i in range(m.getCoordinateSet().getSize())]
            if cols is None:
                cols = own
            elif cols == "opencap":
                cols = [c for c in own if "wrist" not in c and not c.endswith("_beta")]
            rows, worst = place_on_model(model(name), frames, knee_sign, [c for c in cols if c not in own])
            write_motion(os.path.join(args.out, out), rows, cols, degrees, legacy)
            record(out, reps, worst, model=name)

        # sitstand's own model: the first repetition's rise alone, and its whole timeline.
        free = free_the_feet(legs_model, os.path.join(tmp, "free_feet.osim"))
        frames, reps = timeline(postures[:1])
        seat_off, end = reps[0]["seat_off_s"], reps[0]["end_of_rise_s"]
        # The rise alone, its last frame included (in the timeline that frame is standing's).
        so0 = lean_of(postures[0][0]) + lean_of(postures[0][1])[1:]
        rise = [(i / RATE_HZ, profile(so0, cosine(i / RATE_HZ, RISE_S)), 0.0)
                for i in range(int(round(RISE_S * RATE_HZ)) + 1)]
        # Full precision (TimeSeriesTable's writer): the residual check resolves 1e-6 body weight.
        write_motion(os.path.join(args.out, "legs_rise.mot"), legs_motion_rows(rise), LEGS, True, False)
        write_table(os.path.join(args.out, "legs_rise_grf.mot"), GRF_LABELS,
                    [(t, [r[c] for c in GRF_LABELS]) for t, r in grf_rows(free, rise, 0.0)], False, False)
        rise_reps = [dict(reps[0], seat_off_s=0.0, end_of_rise_s=round(end - seat_off, 9))]
        record("legs_rise.mot", rise_reps)
        one = [f for f in frames if f[0] <= end + STAND_S + 1e-9]
        legs = osim.Model(legs_model)
        mass = legs.getTotalMass(legs.initSystem())
        seat_n = 0.35 * mass * 9.8  # the seat's share per foot while seated
        write_motion(os.path.join(args.out, "legs_timeline.mot"), legs_motion_rows(one), LEGS, True, True)
        write_table(os.path.join(args.out, "legs_timeline_grf.mot"), GRF_LABELS,
                    [(t, [r[c] for c in GRF_LABELS]) for t, r in grf_rows(free, one, seat_n)], False, True)
        record("legs_timeline.mot", reps, seat_share_per_foot_n=seat_n)
        truth["legs_model_mass_kg"] = mass
    with open(os.path.join(args.out, "truth.json"), "w", encoding="utf-8") as f:
        json.dump(truth, f, indent=2, sort_keys=True)
        f.write("\n")
    for name, info in truth["files"].items():
        if "placement_worst_deg" in info:
            print(f"{name}: worst deviation of OpenSim's body orientations from the intent (deg): "
                  + ", ".join(f"{k} {v:.2e}" for k, v in info["placement_worst_deg"].items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
