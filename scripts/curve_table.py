#!/usr/bin/python3
"""A learning curve as a small table: trainer_node's progress.csv (one row per iteration, several
MB for an hour) cut into fixed intervals of training time, or of env-steps, one CSV row per interval.

Per interval: the end's iteration and env-steps (or, by env-steps, the end's training minute), the
episodes that ended in it, their success rate (episode-weighted), the mean reward per env-step, and
the means of approx KL, the actor's learning rate and the explained variance. Written to a temp file
and renamed. Intervals of env-steps compare runs that made different numbers of samples in the same
time (a shared machine's speed moves): the same row is the same amount of experience. A run of
several sim workers (train.launch objects:=) also gets each worker's success rate, weighted by that
worker's episodes (its success_<worker> and episodes_<worker> columns).

usage: scripts/curve_table.py RUN_DIR_OR_CSV OUT.csv [--minutes 5 | --env-steps 1e6]
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hs_plots  # noqa: E402

COLUMNS = ["minute_from", "minute_to", "iteration", "env_steps", "episodes", "success_rate", "mean_reward",
           "approx_kl", "learning_rate", "explained_variance"]
# By env-steps: the interval's bounds are env-steps, and the training minute at its end takes the
# place of the env-steps column.
STEP_COLUMNS = ["env_steps_from", "env_steps_to", "iteration", "minute"] + COLUMNS[4:]


def _mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def curve_rows(rows, minutes=None, env_steps=None):
    """The interval rows (dicts of COLUMNS, or of STEP_COLUMNS when env_steps is given) of progress
    rows, cut every `minutes` of training time or every `env_steps` samples (an iteration belongs to
    the interval its last env-step falls in); an interval without rows is left out."""
    by_steps = env_steps is not None
    key, width = ("env_steps", float(env_steps)) if by_steps else ("elapsed_s", 60.0 * minutes)
    bins = {}
    for r in rows:
        at = float(r[key])
        k = int(at // width)
        # By env-steps an iteration whose count lands on a bound (2e6 of 1024-step iterations does
        # not, 200 of 100 does) closes that interval: its samples are the interval's last.
        bins.setdefault(k - 1 if by_steps and k > 0 and at == k * width else k, []).append(r)
    workers = worker_names(rows)
    out = []
    for k in sorted(bins):
        b = bins[k]
        episodes = sum(int(float(r["episodes"])) for r in b)
        won = sum(int(float(r["episodes"])) * (hs_plots.finite(r["success_rate"]) or 0.0) for r in b)
        if by_steps:
            bounds = {"env_steps_from": int(k * width), "env_steps_to": int((k + 1) * width),
                      "iteration": b[-1]["iteration"], "minute": float(b[-1]["elapsed_s"]) / 60.0}
        else:
            bounds = {"minute_from": k * minutes, "minute_to": (k + 1) * minutes,
                      "iteration": b[-1]["iteration"], "env_steps": b[-1]["env_steps"]}
        out.append({
            **bounds,
            "episodes": episodes,
            "success_rate": won / episodes if episodes else None,
            "mean_reward": _mean([hs_plots.finite(r["mean_reward"]) for r in b]),
            "approx_kl": _mean([hs_plots.finite(r["approx_kl"]) for r in b]),
            "learning_rate": _mean([hs_plots.finite(r["learning_rate"]) for r in b]),
            "explained_variance": _mean([hs_plots.finite(r["explained_variance"]) for r in b]),
        })
        for w in workers:
            # A worker's own episode count where the trainer wrote it, else the iteration's.
            n = [int(float(r.get("episodes_" + w) or r["episodes"])) for r in b]
            won = sum(m * (hs_plots.finite(r["success_" + w]) or 0.0) for m, r in zip(n, b))
            out[-1]["success_" + w] = won / sum(n) if sum(n) else None
    return out


def worker_names(rows):
    """The workers of a run with per-worker columns (success_<worker>), in the CSV's order."""
    return [k[len("success_"):] for k in (rows[0] if rows else {}) if k.startswith("success_") and k != "success_rate"]


def write(out, table, names=COLUMNS):
    tmp = out + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=names, lineterminator="\n")
        w.writeheader()
        for row in table:
            w.writerow({k: ("" if v is None else (f"{v:.6g}" if isinstance(v, float) else v)) for k, v in row.items()})
    os.replace(tmp, out)
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", help="a run directory or its progress.csv")
    ap.add_argument("out", help="the CSV to write")
    by = ap.add_mutually_exclusive_group()
    by.add_argument("--minutes", type=float, default=5.0, help="interval length in training minutes (default 5)")
    by.add_argument("--env-steps", type=float, default=None,
                    help="interval length in env-steps (e.g. 1e6) instead of minutes")
    a = ap.parse_args()
    if not a.minutes > 0:
        raise SystemExit("curve_table.py: --minutes must be > 0")
    if a.env_steps is not None and not a.env_steps >= 1:
        raise SystemExit("curve_table.py: --env-steps must be >= 1 (an interval of samples, e.g. 1e6)")
    try:
        rows = hs_plots.progress_rows(a.run)
        for key in ("elapsed_s", "episodes", "success_rate", "iteration", "env_steps"):
            if key not in rows[0]:
                raise ValueError(f"{a.run}: no column '{key}' (is this trainer_node's progress.csv?)")
    except (OSError, ValueError) as e:
        raise SystemExit(f"curve_table.py: {e}")
    table = curve_rows(rows, minutes=a.minutes, env_steps=a.env_steps)
    extra = ["success_" + w for w in worker_names(rows)]
    print(write(a.out, table, (STEP_COLUMNS if a.env_steps is not None else COLUMNS) + extra))
    for row in table:
        s = "-" if row["success_rate"] is None else f"{row['success_rate']:.2f}"
        if a.env_steps is not None:
            print(f"  env-steps {row['env_steps_from'] / 1e6:g}-{row['env_steps_to'] / 1e6:g} M: success {s} "
                  f"({row['episodes']} episodes), minute {row['minute']:.1f}")
        else:
            print(f"  min {row['minute_from']:g}-{row['minute_to']:g}: success {s} ({row['episodes']} episodes), "
                  f"{row['env_steps']} env-steps")
        if extra:
            print("    " + ", ".join(f"{c[len('success_'):]} " + ("-" if row[c] is None else f"{row[c]:.2f}") for c in extra))
