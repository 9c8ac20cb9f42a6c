#!/usr/bin/python3
"""A short report of one composed run (the main job, scripts/demo.sh): what ran, how fast, the
percentage of envs that have passed each milestone over episode time (the paper's per-experiment
figure, from the features in the run's bag), the ownership switches, and links to the video, the
frames and the trained policies' evaluations.

usage: scripts/episode_report.py OUT_DIR
Reads OUT_DIR/{summary.csv,demo.bag} (and eval_*/evaluation.md, env0.avi, frames/ when present);
writes OUT_DIR/report.md and OUT_DIR/score_passing_composed.png (temp file, then rename) and prints
the report's path.
"""
import csv
import glob
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src"))
from humanoid_skills import plots as hs_plots  # noqa: E402


def read_bag(path):
    """Per episode step: envs seen and envs that have passed each milestone / succeeded (episode
    steps counted from each env's `done` flags, so every recorded features message counts); the
    ownership switches; the milestone names."""
    import rosbag  # Debian's python3-rosbag; message classes come from the bag's definitions

    names, counts, passed, switches, t = [], {}, {}, [], None
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages():
            if topic.endswith("/feature_description"):
                names = list(msg.milestone_names)
            elif topic.endswith("/ownership_switch"):
                switches.append((msg.step, msg.env, msg.trigger, len(msg.joints),
                                 sorted(set(msg.from_policy)), sorted(set(msg.to_policy))))
            elif topic.endswith("/features") and names:
                m = len(names)
                if t is None:
                    t = [0] * msg.num_envs
                    ever = [0] * msg.num_envs
                for e in range(msg.num_envs):
                    t[e] = 0 if msg.done[e] else t[e] + 1
                    if t[e] == 0:
                        ever[e] = 0
                    ever[e] = max(ever[e], msg.success[e])
                    counts[t[e]] = counts.get(t[e], 0) + 1
                    row = passed.setdefault(t[e], [0] * (m + 2))
                    for k in range(m):
                        row[k] += msg.milestone_passed[e * m + k]
                    row[m] += ever[e]           # met the grasp criterion at some step of the episode
                    row[m + 1] += msg.success[e]  # meets it at this step
    return names, counts, passed, switches


def main(argv):
    if len(argv) != 2:
        raise SystemExit(__doc__)
    out = argv[1]
    lines = ["# Composed run", ""]
    summary = os.path.join(out, "summary.csv")
    if os.path.isfile(summary):
        rows = hs_plots.read_csv(summary)
        last = rows[-1]
        lines.append(f"- steps: {last['step']}, wall time {float(last['wall_s']):.1f} s, "
                     f"{float(last['env_steps_per_s']):.0f} env-steps/s (whole run, with ROS transport)")
        lines.append(f"- mean pelvis height at the end: {float(last['mean_pelvis_z']):.3f} m; episodes reset: "
                     f"{last['resets_episode']}, non-finite resets: {last['resets_nonfinite']}, rejected commands: "
                     f"{last['rejected_commands']}")
    bag = os.path.join(out, "demo.bag")
    if os.path.isfile(bag):
        names, counts, passed, switches = read_bag(bag)
        if counts:
            steps = sorted(counts)
            csv_path = os.path.join(out, "score_passing_composed.csv")
            tmp = csv_path + ".tmp"
            with open(tmp, "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["episode_step", "time_s", "envs"] + names + ["success"])
                for t in steps:
                    w.writerow([t, t * 0.005, counts[t]] + [100.0 * v / counts[t] for v in passed[t][:-1]])
            os.replace(tmp, csv_path)
            png = hs_plots.score_passing(csv_path, os.path.join(out, "score_passing_composed.png"),
                                         "composed run: envs that have passed each milestone")
            last = steps[-1]
            lines += ["", f"## Milestones (features of the bag, episode steps 0..{last})", "",
                      "| milestone | envs passed by the last recorded step |", "|---|---:|"]
            for k, n in enumerate(names):
                lines.append(f"| {n} | {100.0 * passed[last][k] / counts[last]:.0f} % |")
            lines.append(f"| grasp success (docs/method.md §4 criterion met at some step) | {100.0 * passed[last][len(names)] / counts[last]:.0f} % |")
            lines.append(f"| grasp still met at the last recorded step | {100.0 * passed[last][len(names) + 1] / counts[last]:.0f} % |")
            lines += ["", f"![score passing]({os.path.basename(png)})", ""]
        lines += ["## Ownership switches", ""]
        if switches:
            lines += ["| step | env | trigger | joints | from | to |", "|---:|---:|---|---:|---|---|"]
            for s in switches[:40]:
                lines.append(f"| {s[0]} | {s[1]} | {s[2]} | {s[3]} | {', '.join(s[4])} | {', '.join(s[5])} |")
            if len(switches) > 40:
                lines.append(f"| ... | | {len(switches) - 40} more | | | |")
        else:
            lines.append("No switch in this run (no env met a switch rule of the composition: its milestone reward at the threshold for hold_steps steps).")
        lines.append("")
    lines += ["## Files", ""]
    for name, what in (("env0.avi", "video of env 0"), ("frames", "PNG frames of env 0"), ("demo.bag", "bag (rosbag info)"),
                       ("summary.csv", "progress rows")):
        if os.path.exists(os.path.join(out, name)):
            lines.append(f"- `{name}`: {what}")
    evals = sorted(glob.glob(os.path.join(out, "eval_*", "evaluation.md")))
    if evals:
        lines += ["", "## Trained policies of models/ on their scenarios", ""]
        for e in evals:
            lines += [f"### {os.path.basename(os.path.dirname(e))[5:]}", "", open(e).read().strip(), ""]
    report = os.path.join(out, "report.md")
    tmp = report + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, report)
    print(report)


if __name__ == "__main__":
    main(sys.argv)
