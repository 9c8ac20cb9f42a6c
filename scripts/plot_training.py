#!/usr/bin/python3
"""Learning curves from trainer_node's progress.csv files, or from curve tables of
scripts/curve_table.py (docs/results/*.csv): success rate and reward per step against training
minutes (or, with --env-steps, against env-steps), one line per run, written as one PNG.

usage: scripts/plot_training.py [--env-steps] OUT.png RUN_DIR_OR_CSV[=LABEL] ...
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src"))
from humanoid_skills import plots as hs_plots  # noqa: E402

if __name__ == "__main__":
    args = sys.argv[1:]
    by_env_steps = "--env-steps" in args
    args = [a for a in args if a != "--env-steps"]
    if len(args) < 2:
        raise SystemExit(__doc__)
    runs = []
    for spec in args[1:]:
        path, _, label = spec.partition("=")
        runs.append((path, label or os.path.basename(os.path.normpath(path))))
    try:
        print(hs_plots.learning_curves(args[0], runs, by_env_steps))
    except (OSError, ValueError, KeyError) as e:
        raise SystemExit(f"plot_training.py: {e}")
