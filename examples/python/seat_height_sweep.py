# %% [markdown]
# # How seat height changes hip contact force: a sweep
#
# The whole study at seat heights from 0.35 m to 0.55 m; per height, the least peak hip joint
# contact force over the solvable movements and the mean over the normal ones (N/kg, per leg),
# with intervals over 10 random parameter sets. Run as `python seat_height_sweep.py OUT_DIR`.

# %%
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import sitstand

out = Path(sys.argv[1] if len(sys.argv) > 1 else "sweep_out")
out.mkdir(parents=True, exist_ok=True)

# %% The sweep (one full study per height, 10 trials each)
sweep = sitstand.sweep({"chair.seat_height_m": (0.35, 0.55, 0.05)}, trials=10)
t = sweep.table
j1 = t[t["objective"] == "activation_squared"]
print(j1[["chair.seat_height_m", "movements_adopted", "movements_feasible", "min_peak_hjcf_n_per_kg",
          "normal_mean_peak_hjcf_n_per_kg"]].to_string(index=False))

# %% The figure
fig, ax = plt.subplots(figsize=(6, 4))
h = j1["chair.seat_height_m"]
ax.plot(h, j1["min_peak_hjcf_n_per_kg"], "o-", label="least peak HJCF (solvable movements)")
ax.fill_between(h, j1["min_peak_hjcf_n_per_kg_p05"], j1["min_peak_hjcf_n_per_kg_p95"], alpha=0.2,
                label="5–95 % over 10 parameter sets")
ax.plot(h, j1["normal_mean_peak_hjcf_n_per_kg"], "s--", label="mean peak HJCF, normal movements")
ax.set_xlabel("seat height (m)")
ax.set_ylabel("peak hip joint contact force (N/kg, per leg)")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(out / "seat_height_sweep.png", dpi=120)
sweep.write(out / "files")  # sweep.csv, sweep.json and the figure, as `sitstand sweep` writes
print("wrote", out / "seat_height_sweep.png")
