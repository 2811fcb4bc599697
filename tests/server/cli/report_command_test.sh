#!/usr/bin/env bash
# The researcher's commands on the real fixture sessions: `gda report` writes a
# self-contained folder whose per-phase success equals a count made here from
# the original files (drawn.txt vs chosen.txt) and from the store with sqlite3;
# `gda calibrate-workers` writes a model `gda simulate` reads; `gda export`
# gives Likert answers on 1..7; `gda approve` decides every batch row with a
# reason.
set -euo pipefail
gda="$1"
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../../.." && pwd)
study="$src/tests/fixtures/study"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
data="$tmp/store"
"$gda" import-study "$study/icra2019/fold0/train" --phase f0 --data-dir "$data" >/dev/null 2>&1
"$gda" import-study "$study/v2/fold2/train" --phase v2 --data-dir "$data" >/dev/null 2>&1
db="$data/gda.sqlite3"

# Independent count from the original files: a task the agent acted on has a
# chosen.txt; success when its roles (None dropped) equal the drawn ones.
norm() { tr ';' '\n' <"$1" | grep -v ':None$' | grep -v '^$' | sort | tr '\n' ';'; }
count() {
  local acted=0 ok=0
  for d in "$1"/user_data/*.drawn.txt; do
    c="${d%.drawn.txt}.chosen.txt"
    [ -s "$c" ] || continue
    acted=$((acted + 1))
    [ "$(norm "$d")" = "$(norm "$c")" ] && ok=$((ok + 1))
  done
  echo "$acted $ok"
}
read -r f0_acted f0_ok < <(count "$study/icra2019/fold0/train")
read -r v2_acted v2_ok < <(count "$study/v2/fold2/train")
[ "$f0_acted" -gt 0 ] || { echo "fixture has no acted dialogs"; exit 1; }

"$gda" report --data-dir "$data" --out "$tmp/report" --json 2>"$tmp/report.err" | tail -n 1 >"$tmp/report.json"
grep -q "report: .* dialogs" "$tmp/report.err" || { echo "no summary line:"; cat "$tmp/report.err"; exit 1; }
cmake -DJSON_FILE="$tmp/report.json" -DCHECKS="\
phases.f0.all.acted=$f0_acted:$f0_acted;phases.f0.all.succeeded=$f0_ok:$f0_ok;\
phases.v2.all.acted=$v2_acted:$v2_acted;phases.v2.all.succeeded=$v2_ok:$v2_ok" -P "$here/check_json.cmake"
# The same from the store: dialogs per phase and walking tasks.
n=$(sqlite3 "$db" "SELECT COUNT(*) FROM dialogs d JOIN assignments a ON a.id = d.assignment WHERE a.phase = 'f0'")
walk=$(sqlite3 "$db" "SELECT COUNT(*) FROM dialogs d JOIN assignments a ON a.id = d.assignment WHERE a.phase = 'f0' AND json_extract(d.task, '$.action') = 'walk'")
cmake -DJSON_FILE="$tmp/report.json" -DCHECKS="phases.f0.all.dialogs=$n:$n;phases.f0.walk.dialogs=$walk:$walk" \
  -P "$here/check_json.cmake"
for f in index.html conditions.csv surveys.csv workers.csv worker_labels.csv img/oidx_6.jpg; do
  [ -s "$tmp/report/$f" ] || { echo "report lacks $f"; exit 1; }
done
# Self-contained: nothing is fetched from the network (the SVG namespace is a name, not a fetch).
if grep -Eo '(src|href)="[a-z]+://[^"]*' "$tmp/report/index.html" | head -1 | grep -q .; then
  echo "index.html loads something from the network"; exit 1
fi
grep -q '<svg' "$tmp/report/index.html" || { echo "no plots"; exit 1; }
grep -q "^f0,initial,all,$n," "$tmp/report/conditions.csv" || { echo "conditions.csv lacks f0's row"; exit 1; }

# Calibration and simulation with the model it wrote.
"$gda" calibrate-workers --data-dir "$data" --from f0,v2 --out "$tmp/workers.json" >"$tmp/cal.txt"
grep -q "confirm_role" "$tmp/cal.txt" || { echo "no table:"; cat "$tmp/cal.txt"; exit 1; }
grep -q '"magic": "gda-worker-model"' "$tmp/workers.json" || { echo "no magic in the model"; exit 1; }
"$gda" simulate --commands "$study/commands-sample.jsonl" --workers 6 --worker-model "$tmp/workers.json" \
  --world-dir "$src/data" --json 2>/dev/null | tail -n 1 >"$tmp/sim.json"
cmake -DJSON_FILE="$tmp/sim.json" -DCHECKS="all.dialogs=6:6;all.success=0:1;all.success_low=0:1" -P "$here/check_json.cmake"
"$gda" simulate --commands "$study/commands-sample.jsonl" --workers 3 --repeats 2 --worker-model oracle \
  --world-dir "$src/data" --json 2>/dev/null | tail -n 1 >"$tmp/oracle.json"
cmake -DJSON_FILE="$tmp/oracle.json" -DCHECKS="all.dialogs=6:6;all.success=1:1;all.abandoned=0:0" -P "$here/check_json.cmake"
sed -i 's/"version": 1/"version": 99/' "$tmp/workers.json"
if err=$("$gda" simulate --commands "$study/commands-sample.jsonl" --worker-model "$tmp/workers.json" 2>&1); then
  echo "a newer worker model was accepted"; exit 1
fi
grep -q "newer" <<<"$err" || { echo "unclear error: $err"; exit 1; }

# Export: Likert 1..7, one more than stored.
"$gda" export --format csv --data-dir "$data" --phase f0 --out "$tmp/export" >/dev/null
stored=$(sqlite3 "$db" "SELECT s.tasks_easy FROM surveys s JOIN assignments a ON a.id = s.assignment WHERE a.phase = 'f0' ORDER BY a.id LIMIT 1")
exported=$(sed -n 2p "$tmp/export/surveys.csv" | cut -d, -f5)
[ "$exported" = "$((stored + 1))" ] || { echo "Likert exported $exported, stored $stored"; exit 1; }
head -1 "$tmp/export/dialogs.csv" | grep -q "worker_turns,chosen,success" || { echo "dialogs.csv lacks columns"; exit 1; }

# Approval: codes set on two assignments; right code, wrong code, missing code, unknown assignment.
ids=($(sqlite3 "$db" "SELECT assignment_id FROM assignments WHERE phase = 'f0' ORDER BY id LIMIT 3"))
sqlite3 "$db" "UPDATE assignments SET completion_code = 'GOOD' WHERE assignment_id IN ('${ids[0]}', '${ids[1]}')"
worker() { sqlite3 "$db" "SELECT worker_id FROM assignments WHERE assignment_id = '$1'"; }
{
  echo '"HITId","AssignmentId","WorkerId","AssignmentStatus","Answer.completionCode"'
  echo "\"H\",\"${ids[0]}\",\"$(worker "${ids[0]}")\",\"Submitted\",\"GOOD\""
  echo "\"H\",\"${ids[1]}\",\"$(worker "${ids[1]}")\",\"Submitted\",\"BAD\""
  echo "\"H\",\"${ids[2]}\",\"$(worker "${ids[2]}")\",\"Submitted\",\"\""
  echo "\"H\",\"NOSUCH\",\"W\",\"Submitted\",\"GOOD\""
} >"$tmp/batch.csv"
"$gda" approve --data-dir "$data" --batch "$tmp/batch.csv" --out "$tmp/decisions.csv" >"$tmp/approve.txt"
grep -q "4 rows: 1 approved, 3 rejected" "$tmp/approve.txt" || { echo "unexpected: $(cat "$tmp/approve.txt")"; exit 1; }
head -1 "$tmp/decisions.csv" | grep -q "Approve,Reject,gda.Reason" || { echo "no Approve/Reject columns"; exit 1; }
sed -n 2p "$tmp/decisions.csv" | grep -q ",x,,\"code matches" || { echo "right code not approved: $(sed -n 2p "$tmp/decisions.csv")"; exit 1; }
sed -n 3p "$tmp/decisions.csv" | grep -q "wrong completion code" || { echo "wrong code: $(sed -n 3p "$tmp/decisions.csv")"; exit 1; }
sed -n 4p "$tmp/decisions.csv" | grep -q "missing completion code" || { echo "missing code: $(sed -n 4p "$tmp/decisions.csv")"; exit 1; }
sed -n 5p "$tmp/decisions.csv" | grep -q "never served" || { echo "unknown assignment: $(sed -n 5p "$tmp/decisions.csv")"; exit 1; }
[ -f "$tmp/bonus.csv" ] && [ -f "$tmp/block.csv" ] || { echo "no bonus/block lists"; exit 1; }
echo "ok"
