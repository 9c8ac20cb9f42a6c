#!/usr/bin/python3
"""Learning curves from trainer_node's progress.csv files: success rate and reward per step
against training minutes (and env-steps), one line per run, written as one PNG.

usage: scripts/plot_training.py OUT.png RUN_DIR_OR_CSV[=LABEL] ...
Episodes end only every episode_length steps, so the success rate is drawn over the iterations in
which episodes ended, smoothed over a window of such rows.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    csv_path = os.path.join(path, "progress.csv") if os.path.isdir(path) else path
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{csv_path}: no rows yet")
    return rows


def smooth(xs, ys, window):
    out_x, out_y = [], []
    for i in range(len(ys)):
        lo = max(0, i - window + 1)
        out_x.append(xs[i])
        out_y.append(sum(ys[lo:i + 1]) / (i + 1 - lo))
    return out_x, out_y


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    out = argv[1]
    fig, (ax_s, ax_r) = plt.subplots(1, 2, figsize=(11, 4))
    for spec in argv[2:]:
        path, _, label = spec.partition("=")
        rows = read(path)
        label = label or os.path.basename(os.path.normpath(path))
        t = [float(r["elapsed_s"]) / 60.0 for r in rows]
        rew = [float(r["mean_reward"]) for r in rows]
        ok = [(tm, float(r["success_rate"])) for tm, r in zip(t, rows)
              if r["success_rate"] not in ("nan", "") and not math.isnan(float(r["success_rate"]))]
        if ok:
            xs, ys = smooth([a for a, _ in ok], [b for _, b in ok], 5)
            ax_s.plot(xs, [100 * y for y in ys], label=label)
        xs, ys = smooth(t, rew, 20)
        ax_r.plot(xs, ys, label=label)
    ax_s.set_xlabel("training time (min)")
    ax_s.set_ylabel("success rate (%), 5-row mean")
    ax_s.set_ylim(0, 100)
    ax_s.grid(alpha=0.3)
    ax_s.legend()
    ax_r.set_xlabel("training time (min)")
    ax_r.set_ylabel("reward per env-step, 20-row mean")
    ax_r.grid(alpha=0.3)
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print(out)


if __name__ == "__main__":
    main(sys.argv)
