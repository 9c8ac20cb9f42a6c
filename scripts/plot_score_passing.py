#!/usr/bin/python3
"""The paper's per-experiment figure: percentage of envs that have passed each interaction score
(milestone) over episode time, with the success rate dashed, from an evaluation's
score_passing.csv (trainer_node mode evaluate / evaluate.launch).

usage: scripts/plot_score_passing.py SCORE_PASSING.csv OUT.png [TITLE]
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    with open(argv[1]) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{argv[1]}: no rows")
    names = [k for k in rows[0] if k not in ("episode_step", "time_s", "envs", "success")]
    t = [float(r["time_s"]) for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4))
    for n in names:
        ax.plot(t, [float(r[n]) for r in rows], label=n.replace("_", " "))
    ax.plot(t, [float(r["success"]) for r in rows], "k--", linewidth=2, label="success")
    ax.set_xlabel("episode time (s)")
    ax.set_ylabel("envs that have passed (%)")
    ax.set_ylim(0, 102)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    if len(argv) > 3:
        ax.set_title(argv[3])
    fig.tight_layout()
    tmp = argv[2] + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, argv[2])
    print(argv[2])


if __name__ == "__main__":
    main(sys.argv)
