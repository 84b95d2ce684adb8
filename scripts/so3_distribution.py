"""The distribution of the height lost over SO(3), from campaign folders.

Reads the ``results.parquet`` of one or more folders written by ``mrpquad
robustness`` or ``mrpquad campaign`` (so3, realistic-so3, ...) and prints the
percentiles of the height lost and of the settling time, and draws one figure: the
empirical CDF of the height lost of each run, and the height lost against the
initial tilt.

    mrpquad robustness --n 500 --set controller_variant=1 --out runs/so3-ideal
    mrpquad robustness --n 500 --set tau_motor=0.05 --set mass_error=0.1 \\
        --set inertia_error=-0.1 --set drag_xy=0.1 --set drag_z=0.05 \\
        --set controller_variant=1 --out runs/real-so3
    mrpquad campaign realistic-so3 --n 500 --out runs/realistic-so3
    python scripts/so3_distribution.py runs/so3-ideal runs/real-so3 runs/realistic-so3 \\
        --out runs/so3-height-lost.png
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

PERCENTILES = (50, 75, 90, 95, 99, 100)


def load(folder: Path) -> dict:
    import pandas as pd
    df = pd.read_parquet(Path(folder) / "results.parquet")
    return {"name": Path(folder).name, "n": len(df),
            "success_rate": float(df.success.mean()), "any_nan": bool(df.nan.any()),
            "height_lost": df.height_lost.to_numpy(float),
            "settling_time": df.settling_time.to_numpy(float),
            "tilt0": df.tilt0_deg.to_numpy(float), "success": df.success.to_numpy(bool)}


def table(runs) -> str:
    head = "| run | n | success | NaN | height lost: median / p75 / p90 / p95 / p99 / worst | " \
           "mean | settling: median / p90 / worst |"
    lines = [head, "|---|---|---|---|---|---|---|"]
    for r in runs:
        hl = np.percentile(r["height_lost"], PERCENTILES)
        st = np.nanpercentile(r["settling_time"], (50, 90, 100))
        lines.append(f"| {r['name']} | {r['n']} | {100 * r['success_rate']:.1f} % | "
                     f"{'yes' if r['any_nan'] else 'no'} | "
                     + " / ".join(f"{v:.3f}" for v in hl) + " m | "
                     f"{r['height_lost'].mean():.3f} m | "
                     + " / ".join(f"{v:.2f}" for v in st) + " s |")
    return "\n".join(lines)


def plot(runs, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
    for r in runs:
        x = np.sort(r["height_lost"])
        axs[0].step(x, np.arange(1, len(x) + 1) / len(x), where="post",
                    label=f"{r['name']} (worst {x[-1]:.3f} m)")
        axs[1].scatter(r["tilt0"], r["height_lost"], s=6, label=r["name"])
    axs[0].set_xlabel("height lost [m]")
    axs[0].set_ylabel("share of the starts")
    axs[0].set_title("CDF of the height lost over SO(3)")
    axs[1].set_xlabel("initial tilt [deg]")
    axs[1].set_ylabel("height lost [m]")
    axs[1].set_title("height lost against the initial tilt")
    for ax in axs:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path, help="folders written by mrpquad robustness or mrpquad campaign")
    ap.add_argument("--out", type=Path, default=None, help="write the figure here (PNG)")
    a = ap.parse_args()
    runs = [load(f) for f in a.runs]
    print(table(runs))
    if a.out:
        plot(runs, a.out)
        print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
