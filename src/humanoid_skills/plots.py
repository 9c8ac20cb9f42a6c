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


# The x columns of each CSV kind, told apart by a column only it has: (minutes, env-steps, and the
# factor to minutes). The two curve tables of scripts/curve_table.py hold one mean per interval,
# drawn at the interval's end; progress.csv holds one row per iteration.
_X_COLUMNS = (
    ("minute_from", "minute_to", "env_steps", 1.0, True),       # per-minutes table
    ("env_steps_from", "minute", "env_steps_to", 1.0, True),    # per-env-steps table
    ("elapsed_s", "elapsed_s", "env_steps", 1 / 60.0, False),   # progress.csv
)


def _curve_x(rows, by_env_steps):
    """The x of each row (minutes, or millions of env-steps), and whether the rows are a curve
    table of scripts/curve_table.py rather than a progress.csv."""
    first = rows[0]
    _, minutes, env_steps, to_minutes, table = next((k for k in _X_COLUMNS if k[0] in first), _X_COLUMNS[-1])
    missing = [c for c in ("env_steps", "elapsed_s", "success_rate", "mean_reward") if not table and c not in first]
    if missing:
        raise ValueError(f"no column '{missing[0]}': give a run directory, its progress.csv, or a "
                         "curve table of scripts/curve_table.py")
    if by_env_steps:
        return [float(r[env_steps]) / 1e6 for r in rows], table
    return [float(r[minutes]) * to_minutes for r in rows], table


def trailing_sliver(rows, fraction=0.05):
    """Why the last interval of a curve table is only a run's final seconds (an empty string when it
    is not): it spans under `fraction` of the median interval's iterations. A run stops just past
    the end of its budget, so a table cut every 5 minutes often ends with an interval of one
    iteration, whose mean reward is that of one point of the episodes' cycle (an iteration holding
    the episodes' starts is low), not a mean over the interval; drawn, it reads as a drop or a jump."""
    ends = [finite(r.get("iteration")) for r in rows]
    if len(rows) < 3 or any(e is None for e in ends):
        return ""
    spans = [b - a for a, b in zip([0.0] + ends[:-1], ends)]
    median = sorted(spans[:-1])[(len(spans) - 1) // 2]
    if spans[-1] < fraction * median:
        return f"{spans[-1]:g} iteration{'' if spans[-1] == 1 else 's'}, against a median of {median:g}"
    return ""


def learning_curves(out, runs, by_env_steps=False):
    """Success rate and reward per env-step against training minutes (or, with by_env_steps,
    against millions of env-steps), one line per (path, label). A path is a run directory or its
    progress.csv: episodes end only every episode_length steps, so the success rate is drawn over
    the rows in which episodes ended, smoothed over 5 such rows. Or a curve table of
    scripts/curve_table.py , drawn as it is, one point per interval
    end, so committed curves can be drawn beside new runs; a last interval of a run's final
    seconds only (trailing_sliver) is left out, and said so."""
    fig, (ax_s, ax_r) = plt.subplots(1, 2, figsize=(11, 4))
    xlabel = "env-steps (M)" if by_env_steps else "training time (min)"
    for path, label in runs:
        rows = progress_rows(path)
        t, table = _curve_x(rows, by_env_steps)
        if table:   # an interval with no episode ended (a run's last sliver) has no mean to draw
            keep = [i for i in range(len(rows)) if (finite(rows[i].get("episodes")) or 0) > 0]
            why = trailing_sliver(rows)
            if why:
                print(f"{path}: left out its last interval, a run's final seconds ({why})")
                keep = [i for i in keep if i != len(rows) - 1]
            rows, t = [rows[i] for i in keep], [t[i] for i in keep]
        ok = [(tm, finite(r["success_rate"])) for tm, r in zip(t, rows) if finite(r["success_rate"]) is not None]
        if ok:
            ys = [b for _, b in ok]
            ax_s.plot([a for a, _ in ok], [100 * y for y in (ys if table else _smooth(ys, 5))],
                      marker="." if table else None, label=label)
        reward = [float(r["mean_reward"]) for r in rows]
        ax_r.plot(t, reward if table else _smooth(reward, 20), marker="." if table else None, label=label)
    ax_s.set_xlabel(xlabel)
    ax_s.set_ylabel("success rate (%), 5-row mean or per interval")
    ax_s.set_ylim(0, 100)
    ax_s.grid(alpha=0.3)
    ax_s.legend(fontsize=7)
    ax_r.set_xlabel(xlabel)
    ax_r.set_ylabel("reward per env-step, 20-row mean or per interval")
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
