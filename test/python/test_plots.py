"""pytest: humanoid_skills.plots' readers and an atomically written figure."""
import pytest

from humanoid_skills import plots


def test_finite_reads_numbers_and_refuses_the_rest():
    assert plots.finite("1.5") == 1.5
    assert plots.finite("nan") is None
    assert plots.finite("") is None
    assert plots.finite(None) is None
    assert plots.finite("x") is None


def test_read_csv_refuses_an_empty_file(tmp_path):
    p = tmp_path / "empty.csv"
    p.write_text("a,b\n")
    with pytest.raises(ValueError, match="no rows"):
        plots.read_csv(str(p))


def test_progress_rows_of_a_run_directory(tmp_path):
    (tmp_path / "progress.csv").write_text("iteration,env_steps\n1,64\n2,128\n")
    rows = plots.progress_rows(str(tmp_path))
    assert [r["env_steps"] for r in rows] == ["64", "128"]


def test_trailing_sliver_names_a_last_interval_of_a_few_iterations():
    rows = [{"iteration": str(i)} for i in (100, 200, 300, 301)]
    assert plots.trailing_sliver(rows) == "1 iteration, against a median of 100"
    assert plots.trailing_sliver(rows[:3]) == ""


def test_score_passing_figure_is_written_whole(tmp_path):
    csv_path = tmp_path / "score_passing.csv"
    csv_path.write_text("episode_step,time_s,envs,reach,success\n0,0,4,0,0\n1,0.005,4,50,25\n2,0.01,4,100,50\n")
    out = tmp_path / "fig.png"
    assert plots.score_passing(str(csv_path), str(out), "t") == str(out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not (tmp_path / "fig.png.tmp.png").exists()
