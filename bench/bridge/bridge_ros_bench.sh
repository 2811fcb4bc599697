#!/usr/bin/env bash
# Prints gda-robot-bridge's latency from a transcript received on ~transcript
# to the speech published on ~say in answer (p50, p99, max), over ROS on
# loopback: a real master, a real gda serve with the Initial agent, and the
# scripted person and robot of tests/server/bridge/robot_world_node.cc, for
# ASSIGNMENTS robot assignments of three dialogs each. Also prints the
# bridge's largest peak RSS. Needs the ROS build (rosmaster, roscpp).
# usage: bench/bridge/bridge_ros_bench.sh BUILD_DIR [ASSIGNMENTS (default 5)]
set -euo pipefail
build="$1" runs="${2:-5}"
root="$(cd "$(dirname "$0")/../.." && pwd)"
gda="$build/gda" bridge="$build/gda-robot-bridge" node="$build/tests/server/bridge/gda_robot_world_node"
poses="$root/data/office/room_poses.txt"
for b in "$gda" "$bridge" "$node"; do [ -x "$b" ] || { echo "missing $b (build gda, gda-robot-bridge, gda_robot_world_node)"; exit 2; }; done
command -v rosmaster >/dev/null || { echo "rosmaster not installed"; exit 2; }
tmp=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; rm -rf "$tmp"' EXIT
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
export ROS_MASTER_URI="http://127.0.0.1:$(free_port)" ROS_IP=127.0.0.1 ROS_HOME="$tmp/ros" ROS_LOG_DIR="$tmp/ros/log"
rosmaster --core -p "${ROS_MASTER_URI##*:}" >"$tmp/master.log" 2>&1 &
pids+=($!)
"$gda" phase create bench --shape paper --nearby 3,7,18 --allow-repeat-workers --data-dir "$tmp/var" >/dev/null
"$gda" phase open bench --data-dir "$tmp/var" >/dev/null
port=$(free_port)
"$gda" serve --port "$port" --data-dir "$tmp/var" --log-level warn >"$tmp/serve.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && break; sleep 0.1; done
for i in $(seq "$runs"); do
  "$node" --poses "$poses" --table 3,7,18 --intents "walk 3510|bring d|walk 3520" >"$tmp/world$i.log" 2>&1 &
  node_pid=$!
  pids+=($node_pid)
  for _ in $(seq 100); do grep -q "robot_world: ready" "$tmp/world$i.log" && break; sleep 0.1; done
  "$bridge" --server "127.0.0.1:$port" --room-poses "$poses" --latency-log "$tmp/latency.txt" \
    >"$tmp/bridge$i.log" 2>&1 || { echo "bridge run $i failed:"; tail "$tmp/bridge$i.log"; exit 1; }
  wait "$node_pid" || { echo "world run $i failed:"; tail "$tmp/world$i.log"; exit 1; }
done
grep -ho "peak RSS [0-9.]* MiB" "$tmp"/bridge*.log | sort -t' ' -k3 -n | tail -1 | sed 's/^/bridge /'
python3 - "$tmp/latency.txt" "$runs" <<'PY'
import sys
v = sorted(float(x) for x in open(sys.argv[1]))
pick = lambda p: v[min(len(v) - 1, int(p * (len(v) - 1) + 0.5))]
print(f"transcript received -> speech published over ROS, {len(v)} answers in {sys.argv[2]} assignments:")
print(f"  p50 {pick(0.5):.2f} ms  p99 {pick(0.99):.2f} ms  max {v[-1]:.2f} ms (target p99 <= 50 ms)")
PY
