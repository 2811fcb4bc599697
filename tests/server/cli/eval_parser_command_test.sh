#!/usr/bin/env bash
# `gda eval-parser` on tests/fixtures/eval/commands.jsonl with the Initial agent:
# per-action and per-role lines, a final JSON line whose numbers match the
# fixture (worked out by hand), concept labels that let "yellow can" pick
# oidx_11, and clear errors for a missing or malformed pair file.
set -euo pipefail
gda="$1"
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../../.." && pwd)
pairs="$src/tests/fixtures/eval/commands.jsonl"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

out=$("$gda" eval-parser --pairs "$pairs" --world-dir "$src/data" 2>/dev/null)
for want in "  walk       n=4 " "  bring      n=1 " "  move       n=1 " "  all        n=6 " "  recipient  n=1 " \
            "  goal       n=3 " "latency (parse + ground per command): p50="; do
  grep -qF -- "$want" <<<"$out" || { echo "missing '$want' in:"; echo "$out"; exit 1; }
done
tail -n 1 <<<"$out" >"$tmp/initial.json"
# walter 's office and the lab by the kitchen are exact; the office is
# ambiguous (walk only); the yellow can ties without labels (bring, peggy);
# the move keeps its source and goal but not the unknown "jar"; "qzx vvk"
# does not parse. Roles leave the action out (it is "action"): walk's goals 2 of
# 4, bring's recipient 1 of 2, move's source and goal 2 of 3 (F1 0.8).
cmake -DJSON_FILE="$tmp/initial.json" -DCHECKS="\
commands.all.n=6:6;commands.all.exact=0.333:0.334;commands.all.coverage=0.833:0.834;commands.all.action=0.833:0.834;\
commands.all.no_parse=0.166:0.167;commands.walk.exact=0.5:0.5;commands.walk.role_precision=1:1;\
commands.walk.role_recall=0.5:0.5;commands.bring.exact=0:0;commands.bring.role_recall=0.5:0.5;\
commands.move.role_f1=0.8:0.8;commands.walk.belief_exact=0.5:0.5;\
answers.all.n=6:6;answers.recipient.exact=1:1;answers.patient.exact=0:0;answers.goal.exact=0.333:0.334;\
latency_ms.n=6:6;latency_ms.p99=0:1000" -P "$here/check_json.cmake"

"$gda" eval-parser --pairs "$pairs" --world-dir "$src/data" --labels "$src/data/ispy32/annotations.csv" --json \
  2>/dev/null >"$tmp/labels.json"
cmake -DJSON_FILE="$tmp/labels.json" -DCHECKS="\
commands.bring.exact=1:1;answers.patient.exact=1:1;commands.all.exact=0.5:0.5" -P "$here/check_json.cmake"

if err=$("$gda" eval-parser --pairs "$tmp/none.jsonl" --world-dir "$src/data" 2>&1); then echo "missing file accepted"; exit 1; fi
grep -q "cannot open" <<<"$err" || { echo "unclear error: $err"; exit 1; }
head -n 1 "$pairs" >"$tmp/bad.jsonl"
echo '{"task": {"goal": "3422"}, "command": "go"}' >>"$tmp/bad.jsonl"
if err=$("$gda" eval-parser --pairs "$tmp/bad.jsonl" --world-dir "$src/data" 2>&1); then echo "bad file accepted"; exit 1; fi
grep -q "bad.jsonl:2: no task.action" <<<"$err" || { echo "unclear error: $err"; exit 1; }
echo "ok"
