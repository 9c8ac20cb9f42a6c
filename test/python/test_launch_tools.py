"""pytest: scripts/play_bag (bags cut short are reindexed into a copy, unreadable ones fail) and
scripts/roslaunch_checked (a node that dies with an error fails the launch, which roslaunch does not)."""
import os
import shutil
import socket
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PLAY_BAG = os.path.join(ROOT, "scripts", "play_bag")
CHECKED = os.path.join(ROOT, "scripts", "roslaunch_checked")

rosbag = pytest.importorskip("rosbag")


def _write_bag(path, n=2000):
    import rospy
    from std_msgs.msg import String
    # Small chunks, as a long recording has many: a cut keeps the chunks before it whole.
    with rosbag.Bag(path, "w", chunk_threshold=64 * 1024) as bag:
        for i in range(n):
            bag.write("/sim/state", String(data="x" * 500), rospy.Time(1 + i * 0.01))


def _cut(src, dst, fraction):
    with open(src, "rb") as f:
        data = f.read()
    with open(dst, "wb") as f:
        f.write(data[: int(len(data) * fraction)])


def _check(*args, tmpdir=None):
    env = dict(os.environ, TMPDIR=str(tmpdir)) if tmpdir else None
    return subprocess.run([PLAY_BAG, "--check-only"] + list(args), capture_output=True, text=True, env=env)


def test_a_whole_bag_passes_the_check(tmp_path):
    bag = str(tmp_path / "run.bag")
    _write_bag(bag)
    r = _check(bag, "--topics", "/sim/state")
    assert r.returncode == 0, r.stderr
    assert "2000 messages" in r.stderr


def test_a_bag_cut_in_half_is_reindexed_into_a_copy_and_half_is_recovered(tmp_path):
    whole, cut = str(tmp_path / "whole.bag"), str(tmp_path / "cut.bag")
    _write_bag(whole)
    _cut(whole, cut, 0.5)
    size = os.path.getsize(cut)
    scratch = tmp_path / "scratch"
    scratch.mkdir()
    r = _check(cut, "--topics", "/sim/state", tmpdir=scratch)
    assert r.returncode == 0, r.stderr
    assert "has no index" in r.stderr
    recovered = int(r.stderr.split("recovered ")[1].split(" ")[0])
    assert 700 <= recovered <= 1000, r.stderr  # the whole chunks of the first half
    assert os.path.getsize(cut) == size  # the original is left as it was
    assert "reindexing a copy in " + str(scratch) in r.stderr
    assert os.listdir(scratch) == []  # the copy is removed at the end


def test_unreadable_or_empty_bags_and_missing_topics_fail_with_the_reason(tmp_path):
    garbage = tmp_path / "garbage.bag"
    garbage.write_text("not a bag\n")
    r = _check(str(garbage))
    assert r.returncode == 1 and "cannot be read" in r.stderr
    whole, head = str(tmp_path / "whole.bag"), str(tmp_path / "head.bag")
    _write_bag(whole)
    _cut(whole, head, 0.01)  # inside the first chunk: nothing to recover
    r = _check(head)
    assert r.returncode == 1 and "holds none of the topics" in r.stderr
    r = _check(whole, "--topics", "/other/topic")
    assert r.returncode == 1 and "/sim/state" in r.stderr
    r = _check(str(tmp_path / "missing.bag"))
    assert r.returncode == 1 and "no such file" in r.stderr


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.skipif(shutil.which("roslaunch") is None, reason="needs roslaunch")
def test_a_failing_required_node_fails_roslaunch_checked_but_not_roslaunch(tmp_path):
    launch = os.path.join(ROOT, "test", "fixtures", "launch", "failing_node.launch")
    env = dict(os.environ, ROS_HOME=str(tmp_path), ROS_HOSTNAME="localhost")
    port = _free_port()
    env["ROS_MASTER_URI"] = "http://localhost:%d" % port
    plain = subprocess.run(["roslaunch", "-p", str(port), launch], env=env, capture_output=True, text=True, timeout=120)
    assert "process has died" in plain.stdout + plain.stderr
    assert plain.returncode == 0  # what roslaunch does: the reason for the wrapper
    port = _free_port()
    env["ROS_MASTER_URI"] = "http://localhost:%d" % port
    checked = subprocess.run([CHECKED, "-p", str(port), launch], env=env, capture_output=True, text=True, timeout=120)
    assert checked.returncode == 1, checked.stdout + checked.stderr
    assert "player" in checked.stderr and "exit code 1" in checked.stderr


def _checked_module():
    import importlib.machinery
    import importlib.util
    loader = importlib.machinery.SourceFileLoader("roslaunch_checked", CHECKED)
    spec = importlib.util.spec_from_loader("roslaunch_checked", loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    return mod


def test_a_clean_end_prints_one_plain_line_and_a_failure_keeps_the_banner():
    mod = _checked_module()
    clean = ["\x1b[31m" + "=" * 20 + "REQUIRED process [sim/evaluator-5] has died!\n", "process has finished cleanly\n",
             "log file: x.log\n", "Initiating shutdown!\n", "=" * 20 + "\x1b[0m\n"]
    b = mod.Banner()
    out = "".join(b.line(x) for x in ["before\n"] + clean + ["after\n"]) + b.flush()
    assert out == "before\nroslaunch_checked: [sim/evaluator-5] finished cleanly; the launch shuts down\nafter\n"
    died = [clean[0], "process has died [pid 3, exit code 1, cmd x].\n"] + clean[2:]
    b = mod.Banner()
    out = "".join(b.line(x) for x in died) + b.flush()
    assert out == "".join(died)


def test_the_output_watch_names_failed_nodes_and_ignores_clean_exits():
    mod = _checked_module()
    w = mod.Watch()
    for line in ["[sim/a-1] process has died [pid 12, exit code 1, cmd a].",
                 "\x1b[31m=====REQUIRED process [sim/trainer-3] has died!",
                 "process has died [pid 13, exit code -11, cmd b].",
                 "[sim/b-2] process has finished cleanly",
                 "REQUIRED process [sim/eval-4] has died!",
                 "process has finished cleanly"]:
        w.line(line)
    assert w.failed == [("sim/a-1", 1, False), ("sim/trainer-3", -11, True)]
