#!/usr/bin/python3
"""A learning curve as a small table: trainer_node's progress.csv (one row per iteration, several
MB for an hour) cut into fixed intervals of training time, one CSV row per interval.

Per interval: the end's iteration and env-steps, the episodes that ended in it, their success rate
(episode-weighted), the mean reward per env-step, and the means of approx KL, the actor's learning
rate and the explained variance. Written to a temp file and renamed.

usage: scripts/curve_table.py RUN_DIR_OR_CSV OUT.csv [--minutes 5]
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hs_plots  # noqa: E402

COLUMNS = ["minute_from", "minute_to", "iteration", "env_steps", "episodes", "success_rate", "mean_reward",
           "approx_kl", "learning_rate", "explained_variance"]


def _mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def curve_rows(rows, minutes):
    """The interval rows (dicts of COLUMNS) of progress rows; an interval without rows is left out."""
    bins = {}
    for r in rows:
        bins.setdefault(int(float(r["elapsed_s"]) // (60.0 * minutes)), []).append(r)
    out = []
    for k in sorted(bins):
        b = bins[k]
        episodes = sum(int(float(r["episodes"])) for r in b)
        won = sum(int(float(r["episodes"])) * (hs_plots.finite(r["success_rate"]) or 0.0) for r in b)
        out.append({
            "minute_from": k * minutes,
            "minute_to": (k + 1) * minutes,
            "iteration": b[-1]["iteration"],
            "env_steps": b[-1]["env_steps"],
            "episodes": episodes,
            "success_rate": won / episodes if episodes else None,
            "mean_reward": _mean([hs_plots.finite(r["mean_reward"]) for r in b]),
            "approx_kl": _mean([hs_plots.finite(r["approx_kl"]) for r in b]),
            "learning_rate": _mean([hs_plots.finite(r["learning_rate"]) for r in b]),
            "explained_variance": _mean([hs_plots.finite(r["explained_variance"]) for r in b]),
        })
    return out


def write(out, table):
    tmp = out + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        for row in table:
            w.writerow({k: ("" if v is None else (f"{v:.6g}" if isinstance(v, float) else v)) for k, v in row.items()})
    os.replace(tmp, out)
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", help="a run directory or its progress.csv")
    ap.add_argument("out", help="the CSV to write")
    ap.add_argument("--minutes", type=float, default=5.0, help="interval length in training minutes (default 5)")
    a = ap.parse_args()
    if not a.minutes > 0:
        raise SystemExit("curve_table.py: --minutes must be > 0")
    try:
        rows = hs_plots.progress_rows(a.run)
        for key in ("elapsed_s", "episodes", "success_rate", "iteration", "env_steps"):
            if key not in rows[0]:
                raise ValueError(f"{a.run}: no column '{key}' (is this trainer_node's progress.csv?)")
    except (OSError, ValueError) as e:
        raise SystemExit(f"curve_table.py: {e}")
    table = curve_rows(rows, a.minutes)
    print(write(a.out, table))
    for row in table:
        s = "-" if row["success_rate"] is None else f"{row['success_rate']:.2f}"
        print(f"  min {row['minute_from']:g}-{row['minute_to']:g}: success {s} ({row['episodes']} episodes), "
              f"{row['env_steps']} env-steps")
