"""From a side-view video of someone standing up to each rise's hip contact force, on this
machine (docs/video.md, "In Python").

    python examples/python/video.py VIDEO OUT [HEIGHT_M MASS_KG]

Needs the extra: ``pip install sitstand[video]`` (or ``python -m sitstand.install_video``).
Writes under OUT: ``keypoints.csv`` (the file ``sitstand analyze`` reads), ``analysis/`` (the
files of ``sitstand analyze --motion keypoints.csv``) and ``video.png`` (the hip's height and
flexion over time, each seat-off marked, and each rise's peak hip contact force)."""

import sys
from pathlib import Path

import matplotlib.pyplot as plt

import sitstand

video, out = Path(sys.argv[1]), Path(sys.argv[2])
person = dict(height_m=float(sys.argv[3]), mass_kg=float(sys.argv[4])) if len(sys.argv) > 4 else {}
out.mkdir(parents=True, exist_ok=True)

v = sitstand.from_video(video, progress=True, **person)
print(f"{v.frames} frames, a person in {v.frames_with_pose}, {v.frames_per_s:.1f} frames/s")
s = v.video
obliquity = "not estimated" if s["obliquity_deg"] is None else f"≈ {s['obliquity_deg']:.0f}°"
print(f"the {s['side']} side ({s['side_chosen_by']}); roll {s['roll_deg']:.1f}°; obliquity {obliquity}")
for w in v.analysis.warnings:
    print("warning:", w)
rises = v.rises
print(rises[["repetition", "leg", "seat_off_s", "seat_off_hip_flexion_deg", "peak_hjcf_body_weights"]].to_string(index=False))

(out / "keypoints.csv").write_text(v.keypoints_csv())
v.write(out / "analysis", overwrite=True)

k = v.analysis.kinematics
side = s["side"]
fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
top.plot(k["time_s"], k[f"{side}_hip_height_m"])
top.set_ylabel("hip height (m)")
bottom.plot(k["time_s"], k[f"{side}_hip_flexion_deg"])
bottom.set_ylabel("hip flexion (°)")
bottom.set_xlabel("time (s)")
for _, r in rises.iterrows():
    for ax in (top, bottom):
        ax.axvline(r["seat_off_s"], color="k", lw=0.8, ls="--")
    top.annotate(f"{r['peak_hjcf_body_weights']:.1f} BW", (r["seat_off_s"], top.get_ylim()[1]),
                 va="top", fontsize=8)
fig.suptitle(f"{video.name}: seat-offs (dashed) and each rise's peak hip contact force")
fig.tight_layout()
fig.savefig(out / "video.png", dpi=120)
print(f"wrote {out / 'keypoints.csv'}, {out / 'analysis'}/ and {out / 'video.png'}")
