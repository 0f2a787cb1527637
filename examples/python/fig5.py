# %% [markdown]
# # Fig. 5 of Inai et al. 2018 from Python
#
# The paper's whole study, then peak hip joint contact force (HJCF) against seat-off hip flexion
# for every solvable movement (Fig. 5a), under both objectives, with the least-squares line.
# Run as a script (`python fig5.py OUT_DIR`) or cell by cell (`# %%` cells: VS Code, Jupytext).

# %%
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import sitstand

out = Path(sys.argv[1] if len(sys.argv) > 1 else "fig5_out")
out.mkdir(parents=True, exist_ok=True)

# %% The study (≈ 0.1 s) and its movements table (movements.csv as a DataFrame)
study = sitstand.reproduce()
print("movements adopted:", study.summary["movements_adopted"])
m = study.movements[study.movements["adopted"]]

# %% Fig. 5a: peak HJCF (N/kg, per leg) against seat-off hip flexion (deg)
fig, ax = plt.subplots(figsize=(6, 4))
for key, symbol, colour in [("activation_squared", "J1", "tab:blue"), ("stress_squared", "J2", "tab:orange")]:
    solvable = m[m[f"feasible_{key}"].fillna(False).astype(bool)]
    x = solvable["seat_off_hip_deg"].to_numpy()
    y = solvable[f"peak_hjcf_{key}_n_per_kg"].to_numpy()
    fit = study.summary["objectives"][key]["fit_peak_hjcf_vs_seat_off_hip"]
    ax.scatter(x, y, s=4, color=colour, alpha=0.5, label=f"{symbol} ({len(x)} movements)")
    xs = np.linspace(x.min(), x.max(), 2)
    ax.plot(xs, fit["intercept_n_per_kg"] + fit["slope_n_per_kg_per_deg"] * xs, color=colour,
            label=f"{symbol}: {fit['slope_n_per_kg_per_deg']:.3f} N/kg per deg, R² {fit['r_squared']:.2f}")
    # The fit sitstand reports is the least-squares line of exactly these points.
    slope, intercept = np.polyfit(x, y, 1)
    assert abs(slope - fit["slope_n_per_kg_per_deg"]) < 1e-9 * max(1.0, abs(slope))
ax.set_xlabel("seat-off hip flexion (deg)")
ax.set_ylabel("peak hip joint contact force (N/kg, per leg)")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(out / "fig5a.png", dpi=120)
print("wrote", out / "fig5a.png")

# %% sitstand's own figures are SVG text too (and `study.write(dir)` writes the CLI's files)
figures = study.figures()
print("sitstand's figures:", ", ".join(sorted(figures)))
