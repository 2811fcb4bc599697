#!/usr/bin/env bash
# Prints the HIT definition of a phase (the JSON that `aws mturk create-hit
# --cli-input-json` reads), with the ExternalQuestion filled in.
# usage: hits/print_hit.sh PHASE BASE_URL [REWARD] [ASSIGNMENTS]
#   e.g. hits/print_hit.sh train1 https://gda.example.org 1.50 100
set -euo pipefail
phase="${1:?phase name}"; base="${2:?base URL, https://...}"; reward="${3:-1.50}"; n="${4:-100}"
dir="$(dirname "$0")"
question=$(sed -e "s|\${BASE_URL}|${base%/}|" -e "s|\${PHASE}|${phase}|" "$dir/external_question.xml")
python3 - "$question" "$phase" "$reward" "$n" <<'PY'
import json, sys
question, phase, reward, n = sys.argv[1:]
print(json.dumps({
    "Title": "Give commands to a robot in an office building",
    "Description": "Tell a robot what to do in three short tasks, answer its questions, then a short survey.",
    "Keywords": "robot, dialog, language, research",
    "Reward": reward,
    "MaxAssignments": int(n),
    "AssignmentDurationInSeconds": 3600,
    "LifetimeInSeconds": 7 * 24 * 3600,
    "AutoApprovalDelayInSeconds": 3 * 24 * 3600,
    "RequesterAnnotation": "gda phase " + phase,
    "Question": question,
}, indent=2))
PY
