#!/usr/bin/python3
"""Ask the composer for one ownership switch once the sim has passed a step, the way an operator
switches controllers through controller_manager's service (the main job uses it to hand the body
to the stand-up policy when no env met the composition's grasp rule).

usage: scripts/switch_at_step.py STEP --start P [P ...] --stop P [P ...] [--ns /sim] [--env -1]
                                 [--best-effort] [--timeout 120]
Waits for NS/state_joints to report step >= STEP, calls NS/switch_ownership (STRICT unless
--best-effort; env -1: every env) and prints the composer's answer. Exits 1 when the service
refuses the switch or nothing arrives within the timeout.
"""
import argparse
import sys
import threading

import rospy
from humanoid_skills.msg import BatchJointState
from humanoid_skills.srv import SwitchOwnership, SwitchOwnershipRequest


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("step", type=int)
    ap.add_argument("--start", nargs="+", default=[])
    ap.add_argument("--stop", nargs="+", default=[])
    ap.add_argument("--ns", default="/sim")
    ap.add_argument("--env", type=int, default=-1)
    ap.add_argument("--best-effort", action="store_true")
    ap.add_argument("--timeout", type=float, default=120.0)
    a = ap.parse_args(rospy.myargv()[1:])
    if not a.start and not a.stop:
        ap.error("give --start and/or --stop policies")
    rospy.init_node("switch_at_step", anonymous=True, disable_signals=True)
    reached = threading.Event()

    def on_state(m):
        if m.step >= a.step:
            reached.set()

    sub = rospy.Subscriber(a.ns + "/state_joints", BatchJointState, on_state, queue_size=1)
    if not reached.wait(a.timeout):
        print(f"switch_at_step: {a.ns}/state_joints did not reach step {a.step} within {a.timeout:.0f} s", file=sys.stderr)
        return 1
    sub.unregister()
    rospy.wait_for_service(a.ns + "/switch_ownership", timeout=a.timeout)
    req = SwitchOwnershipRequest(start_policies=a.start, stop_policies=a.stop, env=a.env,
                                 strictness=SwitchOwnershipRequest.BEST_EFFORT if a.best_effort else SwitchOwnershipRequest.STRICT)
    res = rospy.ServiceProxy(a.ns + "/switch_ownership", SwitchOwnership)(req)
    print(f"switch_at_step: after step {a.step}: start {a.start}, stop {a.stop}, env {a.env}: "
          f"{'ok' if res.ok else 'refused'}: {res.message}")
    return 0 if res.ok else 1


if __name__ == "__main__":
    sys.exit(main())
