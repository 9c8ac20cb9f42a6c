#!/usr/bin/python3
"""Learning curves from trainer_node's progress.csv files: success rate and reward per step
against training minutes, one line per run, written as one PNG.

usage: scripts/plot_training.py OUT.png RUN_DIR_OR_CSV[=LABEL] ...
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hs_plots  # noqa: E402

if __name__ == "__main__":
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    runs = []
    for spec in sys.argv[2:]:
        path, _, label = spec.partition("=")
        runs.append((path, label or os.path.basename(os.path.normpath(path))))
    print(hs_plots.learning_curves(sys.argv[1], runs))
