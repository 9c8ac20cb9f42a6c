#!/usr/bin/python3
"""rostest node of fuzz.test: mutated and random messages on every input topic of the pipeline,
then checks that every node still answers and the loop still runs (see fuzz.test)."""
import math
import random
import time
import unittest
from io import BytesIO

import rosnode
import rospy
import rostest
from humanoid_skills.msg import BatchAction, BatchCommand, BatchFeatures, BatchJointState, BatchState

TOPICS = {
    "state": BatchState,
    "state_joints": BatchJointState,
    "features": BatchFeatures,
    "command": BatchCommand,
    "policies/grasp_all/action": BatchAction,
    "policies/grasp_fingers/action": BatchAction,
    "policies/standup_body/action": BatchAction,
}
NODES = ["sim_node", "feature_node", "composer_node", "grasp_all_policy", "grasp_fingers_policy", "standup_body_policy"]
FLOATS = [0.0, 1.0, -1.0, 1e30, -1e30, 3e38, 1e-30, float("nan"), float("inf"), -float("inf")]
INT_RANGE = {"uint8": (0, 255), "int8": (-128, 127), "uint16": (0, 65535), "int16": (-32768, 32767),
             "uint32": (0, 2 ** 32 - 1), "int32": (-2 ** 31, 2 ** 31 - 1), "uint64": (0, 2 ** 64 - 1),
             "int64": (-2 ** 63, 2 ** 63 - 1)}
FUZZ_SECONDS = 15.0


def copy(msg):
    buf = BytesIO()
    msg.serialize(buf)
    out = type(msg)()
    out.deserialize(buf.getvalue())
    return out


def scalar(base, old, rng):
    if base in ("float32", "float64"):
        return rng.choice(FLOATS + [old * rng.uniform(-3, 3) if math.isfinite(old) else 0.0])
    if base in INT_RANGE:
        lo, hi = INT_RANGE[base]
        return rng.choice([lo, hi, min(hi, max(lo, int(old) + 1)), min(hi, max(lo, int(old) - 1)), rng.randint(lo, hi)])
    if base == "string":
        return "".join(chr(rng.randint(1, 255)) for _ in range(rng.randint(0, 40)))
    if base == "bool":
        return rng.random() < 0.5
    return old


def mutate_array(base, value, rng):
    n = len(value)
    kind = rng.randrange(5)
    if base == "uint8":  # genpy keeps uint8[] as bytes
        if kind == 0:
            return b""
        if kind == 1:
            return bytes(value[: rng.randint(0, n)])
        return bytes(rng.randint(0, 255) for _ in range(max(0, n + rng.choice([-1, 0, 0, 1, 7]))))
    value = list(value)
    if kind == 0:
        return []
    if kind == 1:
        return value[: rng.randint(0, max(0, n - 1))]
    if kind == 2:
        return value + [scalar(base, 0.0, rng) for _ in range(rng.randint(1, 50))]
    if kind == 3 and n:
        for _ in range(rng.randint(1, 10)):
            i = rng.randrange(n)
            value[i] = scalar(base, value[i], rng)
        return value
    return [scalar(base, v, rng) for v in value]


def zero_quaternions(msg, rng):
    """link_pose / object_pose with some quaternions (entries 3..6 of each 7) set to zero."""
    for name in ("link_pose", "object_pose"):
        v = list(getattr(msg, name))
        for _ in range(rng.randint(1, 5)):
            if len(v) >= 7:
                k = 7 * rng.randrange(len(v) // 7)
                v[k + 3:k + 7] = [0.0, 0.0, 0.0, 0.0]
        setattr(msg, name, v)
    return msg


def mutate(template, rng):
    msg = copy(template)
    if isinstance(msg, BatchState) and rng.random() < 0.15:
        return zero_quaternions(msg, rng)
    slots = [(s, t) for s, t in zip(msg.__slots__, msg._slot_types) if s != "header"]
    for _ in range(rng.randint(1, 3)):
        name, typ = rng.choice(slots)
        old = getattr(msg, name)
        if typ.endswith("[]"):
            setattr(msg, name, mutate_array(typ[:-2], old, rng))
        elif "/" not in typ:
            setattr(msg, name, scalar(typ, old, rng))
    return msg


def random_message(cls, rng):
    msg = cls()
    for name, typ in zip(msg.__slots__, msg._slot_types):
        if name == "header" or "/" in typ:
            continue
        if typ.endswith("[]"):
            base = typ[:-2]
            n = rng.choice([0, 1, 3, 72, 1000])
            vals = [scalar(base, 0.0, rng) for _ in range(n)]
            setattr(msg, name, bytes(v % 256 for v in vals) if base == "uint8" else vals)
        else:
            setattr(msg, name, scalar(typ, 0, rng))
    return msg


def serializable(msg):
    try:
        msg.serialize(BytesIO())
        return True
    except Exception:  # a value out of its field's range: not something a publisher can send
        return False


class Fuzz(unittest.TestCase):
    def test_every_node_survives_hostile_input_and_the_loop_goes_on(self):
        rng = random.Random(7)
        latest = {}
        subs = [rospy.Subscriber(t, c, lambda m, t=t: latest.__setitem__(t, m), queue_size=1) for t, c in TOPICS.items()]
        deadline = time.time() + 90
        while time.time() < deadline and not all(t in latest for t in TOPICS):
            time.sleep(0.1)
        self.assertTrue(all(t in latest for t in TOPICS), "no template on: %s" % [t for t in TOPICS if t not in latest])
        templates = {t: copy(latest[t]) for t in TOPICS}
        rejected_before = latest["state"].rejected_commands
        # What the pipeline's own nodes publish meanwhile must stay finite.
        me = rospy.get_name()
        bad = []

        def watch(msg, topic):
            if msg._connection_header.get("callerid") == me:
                return
            for name, typ in zip(msg.__slots__, msg._slot_types):
                if typ in ("float32[]", "float64[]") and not all(math.isfinite(v) for v in getattr(msg, name)):
                    bad.append("%s.%s from %s" % (topic, name, msg._connection_header.get("callerid")))
        watchers = [rospy.Subscriber(t, c, watch, callback_args=t, queue_size=100) for t, c in TOPICS.items()]
        pubs = {t: rospy.Publisher(t, c, queue_size=50) for t, c in TOPICS.items()}
        time.sleep(1.0)
        sent = 0
        end = time.time() + FUZZ_SECONDS
        while time.time() < end:
            topic = rng.choice(list(TOPICS))
            msg = mutate(templates[topic], rng) if rng.random() < 0.8 else random_message(TOPICS[topic], rng)
            if serializable(msg):
                pubs[topic].publish(msg)
                sent += 1
                if rng.random() < 0.05:  # duplicated
                    pubs[topic].publish(msg)
                    sent += 1
            time.sleep(0.004)
        rospy.loginfo("fuzz: %d hostile messages sent", sent)
        self.assertGreater(sent, 1000)
        for p in pubs.values():
            p.unregister()
        time.sleep(2.0)
        for node in NODES:
            self.assertTrue(rosnode.rosnode_ping(rospy.resolve_name(node), max_count=1, verbose=False),
                            "%s does not answer after the fuzzing" % node)
        # The loop goes on: the sim steps, its states are finite, features follow, no env held.
        first = latest["state"].step
        deadline = time.time() + 30
        while time.time() < deadline and latest["state"].step < first + 20:
            time.sleep(0.1)
        state = latest["state"]
        self.assertGreaterEqual(state.step, first + 20, "the sim stopped stepping")
        self.assertTrue(all(math.isfinite(v) for v in state.link_pose), "non-finite link poses")
        self.assertEqual(len(state.link_pose), state.num_envs * state.num_links * 7)
        deadline = time.time() + 10
        while time.time() < deadline and not (latest["state"].step > state.step + 5 and not any(latest["state"].held)):
            time.sleep(0.05)
        self.assertFalse(any(latest["state"].held), "the composer no longer commands every env")
        self.assertGreaterEqual(latest["features"].step, state.step, "features no longer follow the states")
        self.assertGreater(latest["state"].rejected_commands, rejected_before, "the sim counted no dropped command")
        self.assertEqual(bad[:10], [], "non-finite values published by the pipeline's nodes")
        for s in subs + watchers:
            s.unregister()


if __name__ == "__main__":
    rospy.init_node("fuzz_inputs")
    rostest.rosrun("humanoid_skills", "test_fuzz", Fuzz)
