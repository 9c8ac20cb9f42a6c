#!/usr/bin/python3
"""bench/object_finger_bound: how high object-finger proximity (docs/method.md §4) can go for one hand on
a cube of a given edge, with the 20 finger points placed as well as possible.

Object-finger proximity is mean_k exp(-alpha * min_j |f_j - Omega_k|) over K = 256 surface samples
(a cube's faces are flat: curvature matching gives them the floor weight, so the samples are
uniform over the surface). The best case for 20 points that cover a given part of the surface is
their k-means centres on it. "whole" covers all six faces (no hand can), "3/4" the part x <= s/4,
"half" the side x <= 0 (a hand wrapped around one side). Real fingers lie along five chains with
fixed segment spacing, so a real grasp scores below these figures.

Usage: bench/object_finger_bound.py [--alpha 20] [--edges 0.04,0.06,0.08,0.10,0.12]
"""
import argparse

import numpy as np


def surface(rng, s, n):
    """n uniform samples on the surface of a cube of edge s centred at 0."""
    face = rng.integers(0, 6, n)
    p = np.empty((n, 3))
    uv = rng.uniform(-s / 2, s / 2, (n, 2))
    for i in range(n):
        ax = face[i] // 2
        other = [a for a in range(3) if a != ax]
        p[i, ax] = (-1 if face[i] % 2 == 0 else 1) * s / 2
        p[i, other] = uv[i]
    return p


def kmeans(rng, x, k, iters=60):
    c = x[rng.choice(len(x), k, replace=False)]
    for _ in range(iters):
        lab = ((x[:, None] - c[None]) ** 2).sum(-1).argmin(1)
        c = np.array([x[lab == j].mean(0) if (lab == j).any() else c[j] for j in range(k)])
    return c


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--alpha", type=float, default=20.0)
    ap.add_argument("--edges", default="0.04,0.06,0.08,0.10,0.12")
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    rng = np.random.default_rng(a.seed)
    print("| cube edge (m) | whole surface | x <= s/4 | half (x <= 0) |")
    print("|---:|---:|---:|---:|")
    for s in [float(e) for e in a.edges.split(",")]:
        omega = surface(rng, s, 256)
        dense = surface(rng, s, 4000)
        row = []
        for mask in (np.ones(len(dense), bool), dense[:, 0] <= s / 4, dense[:, 0] <= 0):
            f = kmeans(rng, dense[mask], 20)
            d = np.sqrt(((omega[:, None] - f[None]) ** 2).sum(-1)).min(1)
            row.append(np.exp(-a.alpha * d).mean())
        print("| %.2f | %.2f | %.2f | %.2f |" % (s, *row))
    print("passing score of object-finger proximity: 0.50 (config/reward/grasp_hand.yaml)")


if __name__ == "__main__":
    main()
