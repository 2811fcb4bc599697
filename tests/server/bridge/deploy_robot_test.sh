#!/usr/bin/env bash
# deploy/robot: the bridge's systemd unit passes systemd-analyze verify with
# nothing to say (install paths pointed at this tree), runs the bridge with
# the room poses and an action log, and the launch file and package.xml are
# well-formed XML whose node is the bridge with every topic remapped.
set -euo pipefail
bridge="$1"
root="$(cd "$(dirname "$0")/../../.." && pwd)"
command -v systemd-analyze >/dev/null || { echo "SKIP: systemd-analyze not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed "s|/opt/gda/build/gda-robot-bridge|$bridge|g; s|/opt/gda/|$root/|g" "$root/deploy/robot/gda-robot-bridge.service" \
  >"$tmp/gda-robot-bridge.service"
(cd "$tmp" && systemd-analyze verify gda-robot-bridge.service) >"$tmp/verify" 2>&1 || { cat "$tmp/verify"; exit 1; }
[ ! -s "$tmp/verify" ] || { cat "$tmp/verify"; echo "systemd-analyze verify warned"; exit 1; }
grep -q -- "--room-poses /opt/gda/data/office/room_poses.txt" "$root/deploy/robot/gda-robot-bridge.service"
python3 - "$root/deploy/robot" <<'PY'
import sys, xml.etree.ElementTree as ET
d = sys.argv[1]
launch = ET.parse(d + "/gda_robot_bridge.launch").getroot()
node = launch.find("node")
assert node.get("type") == "gda-robot-bridge" and node.get("pkg") == "gda_robot_bridge", node.attrib
remapped = {r.get("from") for r in node.findall("remap")}
want = {"~transcript", "~say", "~pointed", "~grasp_request", "~hand_over_request", "~place_request", "~manipulation_result"}
assert remapped == want, remapped ^ want
assert ET.parse(d + "/package.xml").getroot().findtext("name") == "gda_robot_bridge"
PY
"$bridge" --help | grep -q -- "--room-poses" || { echo "--help lacks --room-poses"; exit 1; }
echo ok
