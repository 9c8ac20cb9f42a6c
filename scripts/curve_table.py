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
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src"))
from humanoid_skills import plots as hs_plots  # noqa: E402
from humanoid_skills.curves import COLUMNS, STEP_COLUMNS, curve_rows, worker_names, write  # noqa: E402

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
