#!/bin/bash
# Three real hosts for one training run: network namespaces with their own addresses on one
# bridge (a fourth namespace holds it), nothing else but each host's loopback.
#   host A 10.211.0.1: the ROS master and the trainer (smoke scenario, 2 workers, ITERATIONS)
#   host B 10.211.0.2: sim worker w0        host C 10.211.0.3: sim worker w1
# Each host gets ROS_IP and the master's address only. After two iterations host C's worker is
# killed: the trainer waits for it (no iteration completes without every worker; it warns) and
# carries on when the worker is started again. Passes when the run reaches its last iteration with
# both workers' rollouts, no progress row was written while w1 was away, and each worker's sim_node
# is registered from its own host's address. Prints the run's env-steps/s over the hosts.
# Needs root (ip netns). usage: test/netns_hosts.sh   (exit 0: pass; 77: cannot run here)
# KEEP=1 leaves the logs in the printed folder.
set -uo pipefail
cd "$(dirname "$0")/.."
source scripts/ros_env.sh >/dev/null
[ "$(id -u)" = 0 ] || { echo "netns_hosts: needs root for ip netns; skipped"; exit 77; }
ITERATIONS=${ITERATIONS:-150}
SW=hs_sw_$$ A=hs_a_$$ B=hs_b_$$ C=hs_c_$$
KEEP=${KEEP:-0}
WORK=$(mktemp -d)
cleanup() {
  for ns in "$A" "$B" "$C"; do
    for p in $(ip netns pids "$ns" 2>/dev/null); do kill -INT "$p" 2>/dev/null; done
  done
  sleep 2
  for ns in "$A" "$B" "$C" "$SW"; do
    for p in $(ip netns pids "$ns" 2>/dev/null); do kill -9 "$p" 2>/dev/null; done
    ip netns del "$ns" 2>/dev/null
  done
  if [ "$KEEP" = 1 ]; then echo "netns_hosts: logs in $WORK"; else rm -rf "$WORK"; fi
}
trap cleanup EXIT
ip netns add "$SW" || { echo "netns_hosts: ip netns add failed; skipped"; exit 77; }
ip -n "$SW" link add br0 type bridge && ip -n "$SW" link set br0 up
i=0
for ns in "$A" "$B" "$C"; do
  i=$((i + 1))
  ip netns add "$ns"
  ip link add "hsh$i$$" type veth peer name "hss$i$$"
  ip link set "hsh$i$$" netns "$ns"
  ip link set "hss$i$$" netns "$SW"
  ip -n "$SW" link set "hss$i$$" master br0
  ip -n "$SW" link set "hss$i$$" up
  ip -n "$ns" addr add "10.211.0.$i/24" dev "hsh$i$$"
  ip -n "$ns" link set "hsh$i$$" up
  ip -n "$ns" link set lo up
done
# The links need a moment; a refused connection proves the route.
for ns in "$B" "$C"; do
  reach=0
  for _ in $(seq 1 40); do
    out=$(ip netns exec "$ns" timeout 2 bash -c "exec 3<> /dev/tcp/10.211.0.1/9" 2>&1)
    [[ "$out" == *refused* ]] && { reach=1; break; }
    sleep 0.25
  done
  [ "$reach" = 1 ] || { echo "netns_hosts: FAIL: $ns cannot reach host A"; exit 1; }
done
MASTER=http://10.211.0.1:11311
RUN=$WORK/run
on() {  # on HOST_NS ADDRESS HOME command...: run with that host's ROS environment
  local ns=$1 ip=$2 home=$3
  shift 3
  mkdir -p "$WORK/$home"
  ip netns exec "$ns" env -u ROS_HOSTNAME ROS_IP="$ip" ROS_MASTER_URI=$MASTER ROS_HOME="$WORK/$home" "$@"
}
worker() {  # worker HOST_NS ADDRESS NS SEED LOG: a sim worker of the smoke scenario
  on "$1" "$2" "home_$3" roslaunch humanoid_skills train_worker.launch ns:="$3" seed:="$4" output:=screen \
    scenario_file:="$PWD/test/fixtures/scenario_smoke.yaml" > "$WORK/$5" 2>&1 &
}
rows() { tail -n +2 "$RUN/progress.csv" 2>/dev/null | grep -c . ; }
fail() {
  echo "netns_hosts: FAIL: $*"
  for f in "$WORK"/*.log; do echo "== $f"; grep -v "^ \* \|^$" "$f" | tail -n 15; done
  exit 1
}
on "$A" 10.211.0.1 home_a roslaunch -p 11311 humanoid_skills netns_trainer.launch run_dir:="$RUN" \
  iterations:="$ITERATIONS" > "$WORK/host_a.log" 2>&1 &
trainer=$!
sleep 4
worker "$B" 10.211.0.2 w0 1 host_b.log
worker "$C" 10.211.0.3 w1 2 host_c.log
t0=$(date +%s)
for _ in $(seq 1 150); do [ "$(rows)" -ge 2 ] && break; sleep 1; done
[ "$(rows)" -ge 2 ] || fail "no 2 iterations within 150 s"
uri_b=$(on "$A" 10.211.0.1 home_a /usr/bin/python3 -c \
  "import rosgraph; print(rosgraph.Master('/netns_test').lookupNode('/w0/sim_node'))" 2>/dev/null)
uri_c=$(on "$A" 10.211.0.1 home_a /usr/bin/python3 -c \
  "import rosgraph; print(rosgraph.Master('/netns_test').lookupNode('/w1/sim_node'))" 2>/dev/null)
echo "netns_hosts: w0/sim_node at $uri_b, w1/sim_node at $uri_c"
[[ "$uri_b" == http://10.211.0.2:* && "$uri_c" == http://10.211.0.3:* ]] || fail "the workers are not on their hosts"
# Host C's worker goes away: every process in that namespace.
for p in $(ip netns pids "$C"); do kill -9 "$p" 2>/dev/null; done
sleep 1
away=$(rows)
[ "$away" -lt "$ITERATIONS" ] || fail "the run had ended before w1 was killed; raise ITERATIONS"
sleep 8
[ "$(rows)" = "$away" ] || fail "iterations went on without worker w1 ($away -> $(rows) rows)"
grep -q "no new state + features from every worker" "$WORK/host_a.log" || echo "netns_hosts: (the trainer had not warned yet)"
echo "netns_hosts: w1 away for 8 s: the trainer waited at $away iterations"
worker "$C" 10.211.0.3 w1 2 host_c_again.log
for _ in $(seq 1 150); do
  [ "$(rows)" -ge "$ITERATIONS" ] && [ -f "$RUN/state.pt" ] && break
  kill -0 "$trainer" 2>/dev/null || break
  sleep 1
done
[ "$(rows)" -ge "$ITERATIONS" ] || fail "the run did not reach iteration $ITERATIONS after w1 came back ($(rows) rows)"
rate=$(awk -F, 'NR > 1 { s += $4; n++ } END { if (n) printf "%.0f", s / n }' "$RUN/progress.csv")
echo "netns_hosts: PASS: $ITERATIONS iterations on host A from workers on hosts B and C, w1 killed and restarted" \
  "in between; mean ${rate} env-steps/s over the hosts (2 + 2 envs, $(( $(date +%s) - t0 )) s)"
exit 0
