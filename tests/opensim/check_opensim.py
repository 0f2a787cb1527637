#!/usr/bin/env python3
"""Checks sitstand's OpenSim exports with OpenSim 4.6 itself.

For every export directory given (written by `sitstand export-opensim`):

1. every .mot/.sto file loads with both `opensim.Storage` and `opensim.TimeSeriesTable`, each
   giving the header's row count, the file's labels and, value for value, the numbers in the
   text (parsed here independently);
2. `model.osim` loads, has the expected coordinates and weighs the body mass written in its
   header comment;
3. OpenSim's `InverseDynamicsTool` runs on `model.osim` + `motion.mot` (no filtering) and its
   `<coord>_moment` columns agree with sitstand's `inverse_dynamics.sto` at every frame to within
   --tolerance N·m (the worst difference is printed);
4. with --gait-model (OpenSim's gait10dof18musc.osim), `motion_gait10dof18musc.mot` plays on it
   with the head-arms-trunk centre of mass leaning as sitstand's trunk (within 0.1 deg):
   every coordinate exists and both tali stay put with the feet flat;
5. with --sitstand (the binary), `sitstand analyze` reads `motion.mot` as OpenSim rewrites it
   (`Storage.print`: legacy header, space-padded 8-decimal fields; `STOFileAdapter.write`: the
   version-3 header without counts) and gives the analysis of the original file.

Exit status 0 when every check passes, 1 otherwise. Usage:

    check_opensim.py [--tolerance 1e-3] [--gait-model PATH] [--sitstand BIN] EXPORT_DIR...
"""

import argparse
import contextlib
import json
import math
import os
import re
import subprocess
import sys
import tempfile

import opensim as osim

from osim_bodies import hat_com_lean

FILES = [
    "motion.mot",
    "inverse_dynamics.sto",
    "muscle_forces.sto",
    "hip_contact_force.sto",
    "motion_gait10dof18musc.mot",
]
COORDINATES = [
    f"{c}_{s}" for s in ("r", "l") for c in ("hip_flexion", "knee_angle", "ankle_angle")
]


class Failures:
    def __init__(self):
        self.messages = []

    def check(self, ok, message):
        if not ok:
            self.messages.append(message)
            print(f"  FAIL: {message}")
        return ok


def parse_text(path):
    """Header counts, labels and values of a legacy-header file, read without OpenSim."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    end = lines.index("endheader")
    header = dict(l.split("=", 1) for l in lines[1:end] if "=" in l)
    labels = lines[end + 1].split("\t")
    rows = [[float(v) for v in l.split("\t")] for l in lines[end + 2 :] if l]
    return header, labels, rows


def check_file(path, failures):
    header, labels, rows = parse_text(path)
    name = os.path.basename(path)
    body = open(path, encoding="utf-8").read().split("\nendheader\n", 1)[1]
    failures.check(" " not in body and "\r" not in body, f"{name}: tabs only, \\n endings")
    failures.check(int(header["nRows"]) == len(rows), f"{name}: nRows")
    failures.check(int(header["nColumns"]) == len(labels), f"{name}: nColumns")

    st = osim.Storage(path)
    st_labels = [st.getColumnLabels().get(i) for i in range(st.getColumnLabels().getSize())]
    failures.check(st.getSize() == len(rows), f"{name}: Storage reads {st.getSize()} rows")
    failures.check(st_labels == labels, f"{name}: Storage labels {st_labels}")
    worst_storage = 0.0
    for i in range(st.getSize()):
        sv = st.getStateVector(i)
        worst_storage = max(worst_storage, abs(sv.getTime() - rows[i][0]))
        data = sv.getData()
        for j in range(data.getSize()):
            worst_storage = max(worst_storage, abs(data.get(j) - rows[i][j + 1]))

    tt = osim.TimeSeriesTable(path)
    failures.check(tt.getNumRows() == len(rows), f"{name}: TimeSeriesTable reads {tt.getNumRows()} rows")
    failures.check(list(tt.getColumnLabels()) == labels[1:], f"{name}: TimeSeriesTable labels")
    times = tt.getIndependentColumn()
    worst_table = max(abs(times[i] - rows[i][0]) for i in range(len(rows)))
    for j, label in enumerate(labels[1:]):
        col = tt.getDependentColumn(label)
        worst_table = max(worst_table, max(abs(col[i] - rows[i][j + 1]) for i in range(len(rows))))
    failures.check(worst_storage == 0.0, f"{name}: Storage values differ by {worst_storage}")
    failures.check(worst_table == 0.0, f"{name}: TimeSeriesTable values differ by {worst_table}")
    return len(rows)


@contextlib.contextmanager
def quiet_stdout():
    """Silences what OpenSim prints to stdout from C++ (the model summary of the tools)."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(os.devnull, "w") as null:
        os.dup2(null.fileno(), 1)
        try:
            yield
        finally:
            os.dup2(saved, 1)
            os.close(saved)


def run_inverse_dynamics(export, workdir):
    model = osim.Model(os.path.join(export, "model.osim"))
    tool = osim.InverseDynamicsTool()
    tool.setModel(model)
    tool.setCoordinatesFileName(os.path.join(export, "motion.mot"))
    tool.setLowpassCutoffFrequency(-1)  # no filtering: the motion is exact
    motion = osim.Storage(os.path.join(export, "motion.mot"))
    tool.setStartTime(motion.getFirstTime())
    tool.setEndTime(motion.getLastTime())
    tool.setResultsDir(workdir)
    tool.setOutputGenForceFileName("opensim_inverse_dynamics.sto")
    with quiet_stdout():
        ok = tool.run()
    if not ok:
        raise RuntimeError("InverseDynamicsTool failed")
    return osim.TimeSeriesTable(os.path.join(workdir, "opensim_inverse_dynamics.sto"))


def check_model(export, failures):
    path = os.path.join(export, "model.osim")
    model = osim.Model(path)
    with quiet_stdout():
        state = model.initSystem()
    coords = [model.getCoordinateSet().get(i).getName() for i in range(model.getCoordinateSet().getSize())]
    failures.check(sorted(coords) == sorted(COORDINATES), f"model coordinates {coords}")
    text = open(path, encoding="utf-8").read()
    m = re.search(r"weighs the whole body \(([0-9.]+) kg\)", text)
    failures.check(m is not None and abs(model.getTotalMass(state) - float(m.group(1))) < 1e-3,
                   f"model mass {model.getTotalMass(state)}")


def check_inverse_dynamics(export, tolerance, failures):
    with tempfile.TemporaryDirectory() as work:
        theirs = run_inverse_dynamics(export, work)
        ours = osim.TimeSeriesTable(os.path.join(export, "inverse_dynamics.sto"))
        failures.check(theirs.getNumRows() == ours.getNumRows(), "ID frame count")
        t_ours, t_theirs = ours.getIndependentColumn(), theirs.getIndependentColumn()
        failures.check(max(abs(a - b) for a, b in zip(t_ours, t_theirs)) < 1e-12, "ID frame times")
        worst, where = 0.0, None
        for label in ours.getColumnLabels():
            a = ours.getDependentColumn(label)
            b = theirs.getDependentColumn(label)
            for i in range(ours.getNumRows()):
                d = abs(a[i] - b[i])
                if d > worst:
                    worst, where = d, (label, t_ours[i], a[i], b[i])
        failures.check(worst <= tolerance, f"ID differs by {worst:.3e} N·m > {tolerance} at {where}")
        return worst, where


def check_gait_model(export, gait_model, failures):
    osim.Logger.setLevelString("error")  # the model's bone meshes are not needed
    model = osim.Model(gait_model)
    osim.Logger.setLevelString("warn")
    state = model.initSystem()
    table = osim.TimeSeriesTable(os.path.join(export, "motion_gait10dof18musc.mot"))
    cs = model.getCoordinateSet()
    labels = list(table.getColumnLabels())
    for label in labels:
        failures.check(cs.contains(label), f"gait10dof18musc has no coordinate {label}")
    times = table.getIndependentColumn()
    talus = {s: model.getBodySet().get(f"talus_{s}") for s in ("r", "l")}
    calcn = {s: model.getBodySet().get(f"calcn_{s}") for s in ("r", "l")}
    # The head-arms-trunk centre of mass (every body but the legs') seen from the hip centres
    # leans as sitstand's HAT does: lean = hip flexion - knee flexion + ankle dorsiflexion of
    # sitstand's own motion.mot, row by row (docs/opensim.md).
    ours = osim.TimeSeriesTable(os.path.join(export, "motion.mot"))
    ours_labels = list(ours.getColumnLabels())
    hip_i, knee_i, ankle_i = (ours_labels.index(c) for c in ("hip_flexion_r", "knee_angle_r", "ankle_angle_r"))
    start, drift, tilt, lean_error = {}, 0.0, 0.0, 0.0
    for i in range(table.getNumRows()):
        row = table.getRowAtIndex(i)
        for j, label in enumerate(labels):
            c = cs.get(label)
            v = row[j]
            if c.getMotionType() == osim.Coordinate.Rotational:
                v = math.radians(v)
            c.setValue(state, v, False)
        model.realizePosition(state)
        for s in ("r", "l"):
            p = talus[s].getPositionInGround(state)
            p = (p.get(0), p.get(1), p.get(2))
            start.setdefault(s, p)
            drift = max(drift, max(abs(a - b) for a, b in zip(p, start[s])))
            r = calcn[s].getTransformInGround(state).R()
            tilt = max(tilt, abs(r.convertRotationToBodyFixedXYZ().get(2)))
        q = ours.getRowAtIndex(i)
        lean = q[hip_i] + q[knee_i] + q[ankle_i]  # knee_angle = -flexion (degrees)
        lean_error = max(lean_error, abs(math.degrees(hat_com_lean(model, state)) - lean))
    failures.check(drift < 1e-6, f"gait10dof18musc: talus moves by {drift:.2e} m")
    failures.check(tilt < 1e-9, f"gait10dof18musc: foot tilts by {tilt:.2e} rad")
    # The fit c + w L behind the constant is linear to within 0.09 deg (check_recordings.py).
    failures.check(lean_error < 0.1, f"gait10dof18musc: the HAT's centre of mass leans {lean_error:.3f} deg away from sitstand's trunk")
    return drift, tilt, lean_error


def peak_hjcf(outdir):
    """Peak HJCF (N/kg) of the right leg in the first rise of an `analyze` output."""
    with open(os.path.join(outdir, "rise_1", "movement.json"), encoding="utf-8") as f:
        return json.load(f)["legs"][0]["peak_hjcf_n_per_kg"]


def check_analyze_reads_opensim_files(export, sitstand, failures):
    """sitstand analyze on motion.mot as written by OpenSim's two writers."""
    with tempfile.TemporaryDirectory() as work:
        original = os.path.join(export, "motion.mot")
        storage = os.path.join(work, "storage.mot")
        osim.Storage(original).printToFile(storage, "w")
        table = os.path.join(work, "table.sto")
        osim.STOFileAdapter.write(osim.TimeSeriesTable(original), table)
        peaks = {}
        for name, path in [("original", original), ("Storage", storage), ("TimeSeriesTable", table)]:
            out = os.path.join(work, "out_" + name)
            r = subprocess.run([sitstand, "analyze", "--motion", path, "--out", out],
                               capture_output=True, text=True)
            if not failures.check(r.returncode == 0, f"analyze on the {name} file: {r.stderr.strip()}"):
                return None
            peaks[name] = peak_hjcf(out)
        worst = 0.0
        for name in ("Storage", "TimeSeriesTable"):
            if peaks["original"] is None:
                ok = peaks[name] is None
            else:
                ok = peaks[name] is not None and abs(peaks[name] / peaks["original"] - 1) < 1e-3
                if peaks[name] is not None:
                    worst = max(worst, abs(peaks[name] / peaks["original"] - 1))
            failures.check(ok, f"analyze on the {name} file: peak HJCF {peaks[name]} vs {peaks['original']}")
        return worst


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("exports", nargs="+", help="directories written by sitstand export-opensim")
    ap.add_argument("--tolerance", type=float, default=1e-3, help="largest allowed moment difference, N·m")
    ap.add_argument("--gait-model", help="gait10dof18musc.osim, to check motion_gait10dof18musc.mot on it")
    ap.add_argument("--sitstand", help="the sitstand binary, to analyze motion.mot as OpenSim rewrites it")
    args = ap.parse_args()
    osim.Logger.setLevelString("warn")
    failures = Failures()
    overall = 0.0
    for export in args.exports:
        print(f"{export}:")
        frames = {f: check_file(os.path.join(export, f), failures) for f in FILES}
        check_model(export, failures)
        worst, where = check_inverse_dynamics(export, args.tolerance, failures)
        overall = max(overall, worst)
        print(f"  files load in Storage and TimeSeriesTable ({frames['motion.mot']} frames)")
        print(f"  OpenSim inverse dynamics vs sitstand: worst {worst:.3e} N·m ({where[0]} at t = {where[1]:.3f} s)")
        if args.gait_model:
            drift, tilt, lean_error = check_gait_model(export, args.gait_model, failures)
            print(f"  gait10dof18musc: talus drift {drift:.1e} m, foot tilt {tilt:.1e} rad, HAT centre of mass vs sitstand's lean {lean_error:.3f} deg")
        if args.sitstand:
            worst_rel = check_analyze_reads_opensim_files(export, args.sitstand, failures)
            if worst_rel is not None:
                print(f"  sitstand analyze on OpenSim-written copies: peak HJCF within {worst_rel:.1e} (relative)")
    print(f"worst OpenSim-vs-sitstand moment difference over {len(args.exports)} movements: {overall:.3e} N·m (tolerance {args.tolerance})")
    if failures.messages:
        print(f"{len(failures.messages)} check(s) failed")
        return 1
    print("all OpenSim checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
