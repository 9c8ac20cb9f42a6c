# Sourced by scripts/ros_env.sh (and by test/test_report.cpp alone).
# hs_free_port START: sets HS_PORT to the first port from START up that no master listens on and
# no other script of this package holds, and holds it (a flock on
# ${TMPDIR:-/tmp}/humanoid_skills_ports/PORT.lock, machine-wide like the ports, released when the
# calling shell exits; not from a subshell, which would release it at once). Scripts started side
# by side then never share a master: a roslaunch given the port of a running master joins it, and
# the second run's nodes take the first run's names and shut it down. A port is free only where a
# connection is refused; one that takes over 2 s to answer counts as taken.
hs_free_port() {
  local port=$1 fd rc dir=${TMPDIR:-/tmp}/humanoid_skills_ports
  mkdir -p "$dir"
  while :; do
    exec {fd}> "$dir/$port.lock"
    if flock -n "$fd"; then
      timeout 2 bash -c "exec 3<> /dev/tcp/127.0.0.1/$port" 2> /dev/null && rc=0 || rc=$?
      if [ "$rc" -eq 1 ]; then
        HS_PORT=$port
        return 0
      fi
    fi
    exec {fd}>&-
    port=$((port + 1))
  done
}
