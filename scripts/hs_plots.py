"""Plot helpers shared by scripts/plot_score_passing.py, scripts/plot_training.py and scripts/report.
Every PNG is written to a temporary file and renamed, so a crash never leaves half an image."""
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, out):
    """Writes fig to out atomically (temp file, then rename) and closes it."""
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, out)
    return out


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no rows")
    return rows


def finite(text):
    """float(text), or None for '', 'nan' and anything unparsable."""
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return None if math.isnan(v) else v


def score_passing(csv_path, out, title=""):
    """The paper's per-experiment figure: percentage of envs that have passed each interaction
    score over episode time, the success rate dashed (trainer_node's score_passing.csv)."""
    rows = read_csv(csv_path)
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
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return save(fig, out)


def progress_rows(path):
    """The rows of a run directory's progress.csv (or of a CSV path)."""
    return read_csv(os.path.join(path, "progress.csv") if os.path.isdir(path) else path)


def _smooth(ys, window):
    return [sum(ys[max(0, i - window + 1):i + 1]) / (i + 1 - max(0, i - window + 1)) for i in range(len(ys))]


def learning_curves(out, runs, by_env_steps=False):
    """Success rate and reward per env-step against training minutes (or, with by_env_steps,
    against millions of env-steps), one line per (path, label). Episodes end only every
    episode_length steps, so the success rate is drawn over the rows in which episodes ended,
    smoothed over 5 such rows."""
    fig, (ax_s, ax_r) = plt.subplots(1, 2, figsize=(11, 4))
    key, scale, xlabel = ("env_steps", 1e6, "env-steps (M)") if by_env_steps else ("elapsed_s", 60.0, "training time (min)")
    for path, label in runs:
        rows = progress_rows(path)
        t = [float(r[key]) / scale for r in rows]
        ok = [(tm, finite(r["success_rate"])) for tm, r in zip(t, rows) if finite(r["success_rate"]) is not None]
        if ok:
            ax_s.plot([a for a, _ in ok], [100 * y for y in _smooth([b for _, b in ok], 5)], label=label)
        ax_r.plot(t, _smooth([float(r["mean_reward"]) for r in rows], 20), label=label)
    ax_s.set_xlabel(xlabel)
    ax_s.set_ylabel("success rate (%), 5-row mean")
    ax_s.set_ylim(0, 100)
    ax_s.grid(alpha=0.3)
    ax_s.legend(fontsize=7)
    ax_r.set_xlabel(xlabel)
    ax_r.set_ylabel("reward per env-step, 20-row mean")
    ax_r.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, out)


def bars(out, labels, ours, paper, ylabel, title=""):
    """Side-by-side bars of our rates and the paper's (percent); None draws no bar."""
    fig, ax = plt.subplots(figsize=(max(5, 1.2 * len(labels) + 2), 3.6))
    x = range(len(labels))
    w = 0.38
    ax.bar([i - w / 2 for i in x], [100 * (v or 0) for v in ours], w, label="this package")
    ax.bar([i + w / 2 for i in x], [100 * (v or 0) for v in paper], w, label="paper (reported)", alpha=0.6)
    for i, v in enumerate(ours):
        if v is None:
            ax.text(i - w / 2, 1, "n/a", ha="center", fontsize=7)
    ax.set_xticks(list(x))
    ax.set_xticklabels(labels, fontsize=8, rotation=15)
    ax.set_ylabel(ylabel)
    ax.set_ylim(0, 105)
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=7)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return save(fig, out)
