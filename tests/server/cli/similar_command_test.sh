#!/usr/bin/env bash
# `gda similar` with the built-in WordNet vectors: "head" meets "go" as a verb
# among the lexicon words, "tiny" lists "small" among the vocabulary words,
# and a word without a vector is a clear error.
set -euo pipefail
gda="$1"
out=$("$gda" similar head --k 10 2>/dev/null)
lexicon=$(sed -n '/^nearest lexicon/,/^nearest vocabulary/p' <<<"$out")
grep -qE '^  go +0\.[0-9]+  \(as a verb\)$' <<<"$lexicon" || { echo "no 'go (as a verb)' among head's lexicon words:"; echo "$out"; exit 1; }
out=$("$gda" similar tiny --k 10 2>/dev/null)
vocabulary=$(sed -n '/^nearest vocabulary/,$p' <<<"$out")
grep -qE '^  small ' <<<"$vocabulary" || { echo "no 'small' among tiny's vocabulary words:"; echo "$out"; exit 1; }
if err=$("$gda" similar qzxvvk 2>&1); then echo "a word without a vector was accepted"; exit 1; fi
grep -qF "no vector for 'qzxvvk'" <<<"$err" || { echo "unclear error: $err"; exit 1; }
echo "ok"
