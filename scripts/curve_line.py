#!/usr/bin/python3
"""One column of a curve table (scripts/curve_table.py) on one line, "0.11, 0.35, 0.67", for the
tables of scripts/seed_pairs.sh; a last interval of a run's final seconds only (hs_plots.trailing_sliver)
is left out, as the plots leave it out, and said so on stderr.

usage: scripts/curve_line.py CURVE.csv [COLUMN]   (COLUMN: default success_rate)
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src"))
from humanoid_skills import plots as hs_plots  # noqa: E402

if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        raise SystemExit(__doc__.strip().splitlines()[-2].strip())
    column = sys.argv[2] if len(sys.argv) == 3 else "success_rate"
    try:
        rows = hs_plots.read_csv(sys.argv[1])
    except (OSError, ValueError) as e:
        raise SystemExit(f"curve_line.py: {e}")
    if column not in rows[0]:
        raise SystemExit(f"curve_line.py: {sys.argv[1]}: no column '{column}' (known: {', '.join(rows[0])})")
    why = hs_plots.trailing_sliver(rows)
    if why:
        print(f"curve_line.py: {sys.argv[1]}: last interval left out ({why})", file=sys.stderr)
        rows = rows[:-1]
    print(", ".join("-" if hs_plots.finite(r[column]) is None else f"{hs_plots.finite(r[column]):.2f}" for r in rows))
