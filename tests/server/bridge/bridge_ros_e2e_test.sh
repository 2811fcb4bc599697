#!/usr/bin/env bash
# gda-robot-bridge end to end on loopback: a real ROS master, the scripted
# robot world (tests/server/bridge/robot_world_node.cc: a person speaking, a
# move_base action server, an arm), and a real gda serve with a phase created
# and opened by gda phase. Three dialogs by speech: a navigation, a delivery
# (grasp, drive, hand over) and a navigation whose goal fails. Prints the
# bridge's peak RSS. FAULT is
#   server_kill: gda serve is SIGKILLed in the delivery dialog and restarted;
#     the bridge resumes the same session at the same turn.
#   master_restart: the ROS master dies in the navigation dialog (the dialog
#     goes on over the connections made) and comes back in the delivery
#     dialog, where the world node is replaced by a new one that only the new
#     master knows: the bridge registers with it again and the new node's
#     person, move_base and arm carry the dialog to its end.
# usage: bridge_ros_e2e_test.sh GDA BRIDGE WORLD_NODE POSES FAULT
set -euo pipefail
gda="$1" bridge="$2" node="$3" poses="$4" fault="$5"
command -v rosmaster >/dev/null || { echo "SKIP: rosmaster not installed (python3-rosmaster)"; exit 77; }
tmp=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
fail() { echo "FAIL: $*"; for f in "$tmp"/*.log; do echo "--- $f"; tail -40 "$f"; done; exit 1; }

export ROS_MASTER_URI="http://127.0.0.1:$(free_port)" ROS_IP=127.0.0.1 ROS_HOME="$tmp/ros" ROS_LOG_DIR="$tmp/ros/log"
start_master() {
  rosmaster --core -p "${ROS_MASTER_URI##*:}" >>"$tmp/master.log" 2>&1 &
  master_pid=$!
  pids+=($master_pid)
}
start_master

data="$tmp/var"
"$gda" phase create robot --shape paper --split train --nearby 3,7,18 --data-dir "$data" >/dev/null
"$gda" phase open robot --data-dir "$data" >/dev/null
port=$(free_port)
start_server() {
  "$gda" serve --port "$port" --data-dir "$data" >>"$tmp/serve.log" 2>&1 &
  server_pid=$!
  pids+=($server_pid)
  for _ in $(seq 100); do curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && return 0; sleep 0.1; done
  fail "gda serve did not start"
}
start_server
for _ in $(seq 50); do grep -q "started roscore\|Master initialized\|ROS_MASTER_URI" "$tmp/master.log" 2>/dev/null && break; sleep 0.1; done
sleep 0.5

start_world() {  # LOG, then flags of the world node
  local log="$1"
  shift
  "$node" --poses "$poses" --fail-rooms 3520 --table 3,7,18 --intents "walk 3510|bring d|walk 3520" \
    --release-file "$tmp/release" "$@" >"$log" 2>&1 &
  node_pid=$!
  pids+=($node_pid)
  for _ in $(seq 100); do grep -q "robot_world: ready" "$log" && break; sleep 0.1; done
  grep -q "robot_world: ready" "$log" || fail "the world node did not start"
}
wait_for() {  # LOG PATTERN WHAT
  for _ in $(seq 600); do grep -q "$2" "$1" && return 0; sleep 0.05; done
  fail "$3"
}
case "$fault" in
  server_kill) start_world "$tmp/world.log" --hold-at 1:3 ;;
  master_restart) start_world "$tmp/world.log" --hold-at 0:2,1:1 ;;
  *) echo "FAULT must be server_kill or master_restart"; exit 2 ;;
esac

assignment=ROBOTE2ETEST0001
"$bridge" --server "127.0.0.1:$port" --room-poses "$poses" --assignment-id $assignment \
  --action-log "$tmp/actions.jsonl" --navigation-timeout 10 --manipulation-timeout 10 >"$tmp/bridge.log" 2>&1 &
bridge_pid=$!
pids+=($bridge_pid)

turns_before=0
if [ "$fault" = server_kill ]; then
  # SIGKILL the server while the person is about to give their third answer in
  # the delivery dialog; they answer once it is back, the bridge resumes there.
  wait_for "$tmp/world.log" "^holding before dialog 1 answer 3" "the delivery dialog did not get going"
  turns_before=$(sqlite3 "$data/gda.sqlite3" "SELECT COUNT(*) FROM turns")
  kill -9 "$server_pid"
  wait "$server_pid" 2>/dev/null || true
  touch "$tmp/release.1.3"
  sleep 1
  start_server
else
  wait_for "$tmp/world.log" "^holding before dialog 0 answer 2" "the navigation dialog did not get going"
  kill "$master_pid"
  wait "$master_pid" 2>/dev/null || true
  wait_for "$tmp/bridge.log" "lost the ROS master" "the bridge did not notice the master going away"
  touch "$tmp/release.0.2"
  # The person's next words still reach the bridge without a master.
  wait_for "$tmp/world.log" "^holding before dialog 1 answer 1" "the dialog did not go on without the master"
  kill "$node_pid"
  wait "$node_pid" 2>/dev/null || true
  start_master
  wait_for "$tmp/bridge.log" "ROS master is back" "the bridge did not notice the master coming back"
  sleep 0.5
  start_world "$tmp/world2.log" --first-dialog 1 --prompt-first 1
  wait_for "$tmp/world2.log" "^prompting" "the new node did not speak"
  grep -q "(1 listening)" "$tmp/world2.log" || fail "the new node's words have no listener: the bridge did not register again"
fi
for _ in $(seq 900); do kill -0 "$node_pid" 2>/dev/null || break; sleep 0.1; done
[ "$fault" = master_restart ] && cp "$tmp/world2.log" "$tmp/world.log"
kill -0 "$node_pid" 2>/dev/null && fail "the dialogs did not finish within 90 s"
wait "$node_pid" || fail "the world node failed"
for _ in $(seq 50); do kill -0 "$bridge_pid" 2>/dev/null || break; sleep 0.1; done
wait "$bridge_pid" || fail "the bridge exited with an error"

q() { sqlite3 "$data/gda.sqlite3" "$1"; }
# One assignment, stored like a worker's: three finished dialogs, two sessions (before and after the kill).
[ "$(q "SELECT COUNT(*) FROM assignments WHERE assignment_id='$assignment'")" = 1 ] || fail "assignment not stored"
[ "$(q "SELECT COUNT(*) FROM dialogs d JOIN assignments a ON a.id=d.assignment WHERE a.assignment_id='$assignment' AND d.status='done'")" = 3 ] \
  || fail "not every dialog is done: $(q "SELECT position,status FROM dialogs")"
sessions=$(q "SELECT COUNT(*) FROM sessions s JOIN assignments a ON a.id=s.assignment WHERE a.assignment_id='$assignment'")
if [ "$fault" = server_kill ]; then
  [ "$sessions" -ge 2 ] || fail "expected a second session after the restart, got $sessions"
  [ "$(q "SELECT COUNT(*) FROM turns")" -gt "$turns_before" ] || fail "no turns after the restart"
  grep -q "reconnecting" "$tmp/bridge.log" || fail "the bridge did not notice the server going away"
fi
# Turns are numbered without a gap or a repeat in every dialog.
[ "$(q "SELECT COUNT(*) FROM (SELECT dialog, COUNT(*) n, MAX(turn) m FROM turns GROUP BY dialog) WHERE n != m + 1")" = 0 ] \
  || fail "turns repeated or missing after the resume"

# The actions: navigation done, delivery done (grasp, goal, hand-over), the third goal failed and was said.
lines=$(wc -l <"$tmp/actions.jsonl")
[ "$lines" = 3 ] || fail "expected 3 carried-out tasks, got $lines"
python3 - "$tmp/actions.jsonl" <<'PY' || fail "action log"
import json, sys
a = [json.loads(l) for l in open(sys.argv[1])]
assert a[0]["task"] == {"action": "walk", "goal": "3510"} and a[0]["outcome"] == "succeeded", a[0]
assert a[1]["task"]["action"] == "bring" and a[1]["task"]["recipient"] == "d" and a[1]["outcome"] == "succeeded", a[1]
assert [s["kind"] for s in a[1]["steps"]] == ["grasp", "navigate", "hand_over"], a[1]
assert a[1]["steps"][1]["room"] == "3420", a[1]
assert a[2]["task"] == {"action": "walk", "goal": "3520"} and a[2]["outcome"] == "failed", a[2]
PY
# The session stores what the robot did, dialog by dialog.
[ "$(q "SELECT group_concat(d.position || ':' || r.outcome, ' ') FROM (SELECT dialog, outcome FROM action_results ORDER BY id) r JOIN dialogs d ON d.id = r.dialog")" = "0:succeeded 1:succeeded 2:failed" ] \
  || fail "action_results: $(q "SELECT * FROM action_results")"
[ "$(q "SELECT json_extract(steps, '\$[0].detail') FROM action_results r JOIN dialogs d ON d.id = r.dialog WHERE d.position = 2")" = "ABORTED: blocked corridor" ] \
  || fail "the failed step's detail is not stored"
"$gda" export --format jsonl --data-dir "$data" --out "$tmp/export" >/dev/null
[ "$(wc -l <"$tmp/export/action_results.jsonl")" = 3 ] || fail "gda export: $(cat "$tmp/export/action_results.jsonl")"
grep -q "move_base: goal 3420" "$tmp/world.log" || fail "no move_base goal for Dave's office"
grep -q "heard: I could not reach room thirty-five twenty." "$tmp/world.log" || fail "the failed goal was not said"
grep -q "hand_over_request" "$tmp/world.log" || fail "no hand-over request"
rss=$(grep -o "peak RSS [0-9.]* MiB" "$tmp/bridge.log" | grep -o "[0-9.]*" | head -1)
echo "bridge peak RSS: $rss MiB (limit 50)"
python3 -c "import sys; sys.exit(0 if float('$rss') <= 50 else 1)" || fail "bridge RSS $rss MiB over 50"
[ -z "${GDA_TEST_VERBOSE:-}" ] || { cat "$tmp/world.log"; cat "$tmp/bridge.log"; cat "$tmp/actions.jsonl"; }
echo "ok ($fault): navigation, delivery and a failed goal by speech over ROS; $sessions session(s)"
