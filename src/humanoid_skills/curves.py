"""Learning curves as small tables: trainer_node's progress.csv cut into fixed intervals of
training time or of env-steps (scripts/curve_table.py is the command line)."""

import csv
import os

from humanoid_skills import plots as hs_plots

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
