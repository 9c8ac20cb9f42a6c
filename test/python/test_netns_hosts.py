"""pytest: the trainer and a sim worker on two real hosts (network namespaces; test/netns_hosts.sh)."""
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_a_worker_on_another_host_trains_for_the_trainer():
    r = subprocess.run(["bash", os.path.join(ROOT, "test", "netns_hosts.sh")], capture_output=True, text=True,
                       timeout=600)
    if r.returncode == 77:
        pytest.skip(r.stdout.strip())
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]
    assert "PASS" in r.stdout
