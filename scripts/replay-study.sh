#!/usr/bin/env bash
# Replays the 2017-18 studies: imports the ICRA 2019 initialization and three
# training folds (and the later v2 folds) as phases, then retrains in the
# paper's order and prints each snapshot's figures on the validation slice
# (the ICRA workers every retrain held out from choosing its parser; the
# concept models learnt their votes and descriptions too, see gda retrain
# --validated-concepts) and,
# for the snapshots learnt from ICRA only, on every first command of the v2 study.
#
# usage: scripts/replay-study.sh OUT [STUDY_DIR]
#   OUT        new folder: OUT/store (the database) and the snapshot folders
#              initial, after-fold0, after-fold1, trained (cumulative after fold2;
#              each retrained from initial on all folds so far),
#              trained-perception (Trained*: concepts only), trained-all (ICRA + v2)
#   STUDY_DIR  the studies' data (default: ../shared/data/study beside this tree,
#              or $GDA_STUDY_DIR)
# env: GDA (the gda binary, default build/gda), GDA_RETRAIN_FLAGS (extra retrain flags)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/replay-study.sh OUT [STUDY_DIR]}
study=${2:-${GDA_STUDY_DIR:-../shared/data/study}}
gda=${GDA:-build/gda}
if [ -e "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
  echo "replay-study: $out exists and is not empty (snapshots are immutable); choose a new OUT" >&2
  exit 2
fi
for d in icra2019/init icra2019/fold0/train icra2019/fold1/train icra2019/fold2/train; do
  [ -d "$study/$d" ] || { echo "replay-study: no $study/$d (give STUDY_DIR)" >&2; exit 2; }
done
mkdir -p "$out"
store=(--data-dir "$out/store")
flags=(--threads 2 ${GDA_RETRAIN_FLAGS:-})

echo "== import" >&2
"$gda" import-study "$study/icra2019/init" --phase icra-init --shape init --json "${store[@]}"
for f in 0 1 2; do
  "$gda" import-study "$study/icra2019/fold$f/train" --phase "icra-fold$f" --json "${store[@]}"
done
v2=()
for f in 0 1 2; do
  if [ -d "$study/v2/fold$f/train" ]; then
    "$gda" import-study "$study/v2/fold$f/train" --phase "v2-fold$f" --json "${store[@]}"
    v2+=("v2-fold$f")
  fi
done

echo "== retrain" >&2
"$gda" snapshot seed --out "$out/initial"
retrain() { "$gda" retrain "${store[@]}" "${flags[@]}" --json "$@" >>"$out/retrain.jsonl"; }
retrain --from icra-fold0 --base "$out/initial" --out "$out/after-fold0"
# Cumulative as in the paper: each agent is retrained from the Initial agent on
# the seed pairs plus everything induced from this fold and all earlier ones
# (chaining parsers compounds the errors of each round's induced entries).
retrain --from icra-fold0,icra-fold1 --base "$out/initial" --out "$out/after-fold1"
retrain --from icra-fold0,icra-fold1,icra-fold2 --base "$out/initial" --out "$out/trained"
retrain --what perception --from icra-fold0,icra-fold1,icra-fold2 --base "$out/initial" --out "$out/trained-perception"
all=icra-fold0,icra-fold1,icra-fold2
for p in "${v2[@]}"; do all="$all,$p"; done
retrain --from "$all" --base "$out/initial" --out "$out/trained-all"

echo "== validation slice: first commands of the ICRA workers held out (share 0.2, seed 1) from the parser" >&2
printf '%-20s %9s %8s %8s %8s %8s %8s %11s %8s %9s\n' snapshot commands full walk bring move action "no parse" answers promotable
# row SNAPSHOT EVAL_JSON: one line of the table
row() {
  python3 - "$1" "$2" <<'PY'
import json, sys, os
snap = sys.argv[1]
e = json.load(open(sys.argv[2]))["commands"]
m = json.load(open(os.path.join(snap, "manifest.json")))
pct = lambda t, k: 100.0 * t[k]
a = e["all"]
promotable = m.get("promotable", "-")
# answers: the role answers of the same dialogs ("Where should I go?" "bob 's office") read right
answers = json.load(open(sys.argv[2])).get("answers", {}).get("all", {"exact": 0})
print("%-20s %9d %7.1f%% %7.1f%% %7.1f%% %7.1f%% %7.1f%% %10.1f%% %7.1f%% %9s" % (
    os.path.basename(snap), a["n"], pct(a, "exact"), pct(e["walk"], "exact"), pct(e["bring"], "exact"),
    pct(e["move"], "exact"), pct(a, "action"), 100 - pct(a, "coverage"), pct(answers, "exact"), promotable))
PY
}
for s in initial after-fold0 after-fold1 trained trained-perception trained-all; do
  "$gda" eval-parser "${store[@]}" --from icra-fold0,icra-fold1,icra-fold2 --held-out 0.2 --seed 1 \
    --model "$out/$s" --json 2>/dev/null >"$out/$s.eval.json"
  row "$out/$s" "$out/$s.eval.json"
done
if [ ${#v2[@]} -gt 0 ]; then
  # Another study's workers and HITs, which none of the ICRA snapshots learnt
  # from: the nearest thing here to the studies' test conditions.
  echo "== every first command of the v2 study (no snapshot below learnt from it)" >&2
  printf '%-20s %9s %8s %8s %8s %8s %8s %11s %8s %9s\n' snapshot commands full walk bring move action "no parse" answers promotable
  v2_phases=$(IFS=,; echo "${v2[*]}")
  for s in initial after-fold0 after-fold1 trained trained-perception; do
    "$gda" eval-parser "${store[@]}" --from "$v2_phases" --model "$out/$s" --json 2>/dev/null >"$out/$s.eval-v2.json"
    row "$out/$s" "$out/$s.eval-v2.json"
  done
fi
