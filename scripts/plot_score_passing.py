#!/usr/bin/python3
"""The paper's per-experiment figure: percentage of envs that have passed each interaction score
(milestone) over episode time, with the success rate dashed, from an evaluation's
score_passing.csv (trainer_node mode evaluate / evaluate.launch).

usage: scripts/plot_score_passing.py SCORE_PASSING.csv OUT.png [TITLE]
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src"))
from humanoid_skills import plots as hs_plots  # noqa: E402

if __name__ == "__main__":
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    print(hs_plots.score_passing(sys.argv[1], sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else ""))
