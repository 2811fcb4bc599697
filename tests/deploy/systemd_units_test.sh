#!/usr/bin/env bash
# deploy/systemd: systemd-analyze verify passes with nothing to say, the
# sandbox is there (offline security exposure under a bound), gda.service
# never carries the admin token on its command line; gda-retrain.service's
# ExecStart with its Environment= runs the nightly job on imported
# conversations, and deploy/cron/gda-retrain's command line does too.
set -euo pipefail
gda="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
command -v systemd-analyze >/dev/null || { echo "SKIP: systemd-analyze not installed (apt-get install systemd)"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The units name the install paths of deploy/README.md; here they are this tree and this build.
for u in gda.service gda-retrain.service gda-retrain.timer; do
  sed "s|/opt/gda/build/gda|$gda|g; s|/opt/gda/|$root/|g" "$root/deploy/systemd/$u" >"$tmp/$u"
done
(cd "$tmp" && systemd-analyze verify gda.service gda-retrain.service gda-retrain.timer) >"$tmp/verify" 2>&1 \
  || { cat "$tmp/verify"; echo "systemd-analyze verify failed"; exit 1; }
[ ! -s "$tmp/verify" ] || { cat "$tmp/verify"; echo "systemd-analyze verify warned"; exit 1; }
# Exposure on systemd's 0-100 scale (it prints tenths: 2.5 = 25).
systemd-analyze security --offline=yes --threshold=25 "$tmp/gda.service" >"$tmp/sec" 2>&1 \
  || { tail -3 "$tmp/sec"; echo "gda.service is not sandboxed enough"; exit 1; }
systemd-analyze security --offline=yes --threshold=25 "$tmp/gda-retrain.service" >"$tmp/sec" 2>&1 \
  || { tail -3 "$tmp/sec"; echo "gda-retrain.service is not sandboxed enough"; exit 1; }
for want in "ProtectSystem=strict" "ReadWritePaths=/var/lib/gda" "NoNewPrivileges=yes" "PrivateTmp=yes" \
            "Restart=on-failure" "User=gda"; do
  grep -qx "$want" "$root/deploy/systemd/gda.service" || { echo "gda.service lacks $want"; exit 1; }
done
! grep -q -- "--admin-token" "$root/deploy/systemd/gda.service" || { echo "the admin token is on the command line"; exit 1; }
grep -qx "Unit=gda-retrain.service" "$root/deploy/systemd/gda-retrain.timer" || { echo "the timer starts another unit"; exit 1; }

# The retrain unit's command, with its environment, on a data dir of imported conversations.
d="$tmp/var-lib-gda"
"$gda" import-study "$root/tests/fixtures/study/icra2019/fold0/train" --phase a --data-dir "$d" >/dev/null 2>&1
env_line=$(sed -n 's/^Environment=//p' "$tmp/gda-retrain.service" | sed "s|/var/lib/gda|$d|g")
exec_line=$(sed -n 's/^ExecStart=//p' "$tmp/gda-retrain.service")
out=$(env $env_line GDA_RETRAIN_EPOCHS=1 $exec_line)
grep -q "^nightly-retrain: promoted" <<<"$out" || { echo "the unit's command: $out"; exit 1; }

# The cron entry: six fields before the command, run as gda; its command, run here, finds nothing new.
line=$(grep -E '^[0-9*]' "$root/deploy/cron/gda-retrain")
read -r minute hour dom month dow user command <<<"$line"
[ "$minute $hour $dom $month $dow $user" = "30 3 * * * gda" ] || { echo "unexpected schedule: $line"; exit 1; }
gda_bin=$(sed -n 's/^GDA_BIN=//p' "$root/deploy/cron/gda-retrain")
[ "$gda_bin" = /opt/gda/build/gda ] || { echo "cron's GDA_BIN is $gda_bin"; exit 1; }
command=$(sed "s|/opt/gda/|$root/|g; s|/var/lib/gda|$d|g" <<<"$command")
GDA_BIN="$gda" bash -c "$command"
grep -q "nightly-retrain: nothing new" "$d/retrain.log" || { cat "$d/retrain.log"; echo "the cron command did not run the job"; exit 1; }
echo ok
