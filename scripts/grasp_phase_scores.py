#!/usr/bin/python3
"""scripts/grasp_phase_scores: where in an episode the gates of a grasp reward graph are open.

Reads a bag of NS/features and NS/feature_description recorded while a checkpoint was evaluated
(scripts/grasp_phase_scores.sh records one) and prints, for one hand, the distribution of
interior-normal alignment in the steps that meet the grasp criterion (docs/method.md §4) and in the failing
steps of the second half of episodes (palm far, I(h) < 0.5, and palm near), then the share of
each set that an enforced alignment edge with passing score g would open (A = alignment - g > 0),
for the g of --gates. Made to choose the edge passing score of config/reward/grasp_hand_align.yaml
(docs/training.md, v9): an edge that is shut while the grasp holds rewards the grasp scores only on
the approach.

--score NAME shows another score the same way (hand_object_proximity: the share of each set that
an enforced edge from the palm would open, as chosen for config/reward/grasp_hand_palmgate.yaml).

usage: scripts/grasp_phase_scores.py BAG [BAG ...] [--hand 1] [--score interior_normal_alignment]
                                   [--gates 0,0.1,0.2,0.3,0.5]
"""
import argparse
import sys

import numpy as np


def read(path, hand, score):
    """(score, I(h), success, episode step) per recorded step and env, as (T, N) arrays."""
    import rosbag  # Debian's python3-rosbag

    names, values, palm, success, phase = None, [], [], [], []
    step_in_episode = None
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages():
            if topic.endswith("/feature_description"):
                names = list(msg.score_names)
                if score not in names:
                    sys.exit(f"{path}: no score {score!r} (the bag's scores: {', '.join(names)})")
                continue
            if names is None:
                continue  # latched description not yet seen
            n, s = msg.num_envs, msg.num_scores
            scores = np.asarray(msg.scores, dtype=float).reshape(n, 2, s)[:, hand, :]
            done = np.frombuffer(msg.done, np.uint8).astype(bool)
            step_in_episode = np.zeros(n, int) if step_in_episode is None else step_in_episode + 1
            step_in_episode[done] = 0
            values.append(scores[:, names.index(score)])
            palm.append(scores[:, names.index("hand_object_proximity")])
            success.append(np.frombuffer(msg.success, np.uint8).astype(bool))
            phase.append(step_in_episode.copy())
    if not values:
        sys.exit(f"{path}: no features messages after a feature_description (record both topics)")
    return tuple(np.array(x) for x in (values, palm, success, phase))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bags", nargs="+")
    ap.add_argument("--hand", type=int, default=1, help="0 left, 1 right (grasp_hand_quick's)")
    ap.add_argument("--score", default="interior_normal_alignment", help="the score whose distribution is shown")
    ap.add_argument("--gates", default="0,0.1,0.2,0.3,0.5")
    args = ap.parse_args()
    gates = [float(g) for g in args.gates.split(",")]
    pct = [10, 25, 50, 75, 90]
    for path in args.bags:
        values, palm, success, phase = read(path, args.hand, args.score)
        late = phase >= phase.max() // 2
        sets = {"success steps": success,
                "late failing steps, palm far (I(h) < 0.5)": late & ~success & (palm < 0.5),
                "late failing steps, palm near": late & ~success & (palm >= 0.5)}
        print(f"\n{path}: {values.shape[0]} steps x {values.shape[1]} envs, success in {success.mean():.3f} of them")
        print(f"\n| steps | n | {args.score} p10 / p25 / p50 / p75 / p90 | " +
              " | ".join(f"share above {g:g}" for g in gates) + " |")
        print("|---|---:|---|" + "---:|" * len(gates))
        for label, sel in sets.items():
            a = values[sel]
            if a.size == 0:
                print(f"| {label} | 0 | - |" + " - |" * len(gates))
                continue
            q = " / ".join(f"{v:.2f}" for v in np.percentile(a, pct))
            print(f"| {label} | {a.size} | {q} | " + " | ".join(f"{(a > g).mean():.2f}" for g in gates) + " |")


if __name__ == "__main__":
    main()
