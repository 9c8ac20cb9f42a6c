"""pytest: humanoid_skills.curves against hand-computed intervals of a small progress log."""
import csv

import pytest

from humanoid_skills import curves


def _rows():
    # 6 iterations, 100 env-steps and 30 s each; worker columns for two workers a and b.
    rows = []
    for i in range(1, 7):
        rows.append({"iteration": str(i), "env_steps": str(100 * i), "elapsed_s": str(30.0 * i),
                     "episodes": "2", "success_rate": "0.5" if i % 2 else "1.0", "mean_reward": str(float(i)),
                     "approx_kl": "0.01", "learning_rate": "1e-4", "explained_variance": "nan",
                     "episodes_a": "1", "success_a": "1.0", "episodes_b": "1", "success_b": "0.0"})
    return rows


def test_minutes_intervals_weight_success_by_episodes():
    table = curves.curve_rows(_rows(), minutes=1.0)
    # elapsed 30..180 s: minute 0 holds 30 s, minute 1 holds 60 and 90 s, minute 2 holds 120 and 150 s, minute 3 holds 180 s.
    assert [r["minute_from"] for r in table] == [0.0, 1.0, 2.0, 3.0]
    assert [r["episodes"] for r in table] == [2, 4, 4, 2]
    assert table[1]["success_rate"] == pytest.approx((2 * 1.0 + 2 * 0.5) / 4)
    assert table[1]["mean_reward"] == pytest.approx(2.5)
    assert table[0]["explained_variance"] is None  # nan is no number
    assert table[1]["success_a"] == pytest.approx(1.0)
    assert table[1]["success_b"] == pytest.approx(0.0)


def test_env_steps_interval_closes_on_its_bound():
    table = curves.curve_rows(_rows(), env_steps=200)
    # 100, 200 | 300, 400 | 500, 600: an iteration landing on a bound closes that interval.
    assert [(r["env_steps_from"], r["env_steps_to"]) for r in table] == [(0, 200), (200, 400), (400, 600)]
    assert [r["iteration"] for r in table] == ["2", "4", "6"]
    assert table[2]["minute"] == pytest.approx(3.0)


def test_worker_names_and_write_round_trip(tmp_path):
    rows = _rows()
    assert curves.worker_names(rows) == ["a", "b"]
    assert curves.worker_names([]) == []
    out = tmp_path / "t.csv"
    table = curves.curve_rows(rows, minutes=2.0)
    curves.write(str(out), table, curves.COLUMNS + ["success_a", "success_b"])
    with open(out) as f:
        back = list(csv.DictReader(f))
    assert len(back) == len(table)
    assert float(back[0]["success_rate"]) == pytest.approx(table[0]["success_rate"])
    assert back[0]["explained_variance"] == ""
    assert not (tmp_path / "t.csv.tmp").exists()
