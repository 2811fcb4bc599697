#!/usr/bin/env bash
# `gda world` on the built-in world prints the expected counts; a broken world (or hits/hit_text.json)
# fails with file:line (file: what).
set -euo pipefail
gda="$1"
out=$("$gda" world)
for want in "rooms: 26  people: 9" "objects: 32" "contexts: 17" "look-fc7: 4096 dims" "predicates: 81" \
            "seed pairs: 44"; do
  grep -qF "$want" <<<"$out" || { echo "missing '$want' in:"; echo "$out"; exit 1; }
done
json=$("$gda" world --json)
grep -q '"rooms": 26' <<<"$json" || { echo "bad JSON: $json"; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
src=$(cd "$(dirname "$0")/../../.." && pwd)
cp -r "$src/data" "$tmp/data"
chmod -R u+w "$tmp/data"
sed -i '12s/.*/lab 3414a/' "$tmp/data/office/static_facts.txt"
if err=$("$gda" world --world-dir "$tmp/data" 2>&1); then echo "broken world loaded"; exit 1; fi
grep -q "static_facts.txt:12: expected pred(arg, ...)" <<<"$err" || { echo "unclear error: $err"; exit 1; }
cp "$src/data/office/static_facts.txt" "$tmp/data/office/static_facts.txt"
"$gda" world --world-dir "$tmp/data" >/dev/null

# What serve builds the Initial agent from is checked too, by file:line.
pairs="$tmp/data/parsing/parser_init_commands.txt"
line=$(grep -n '^M : ' "$pairs" | sed -n 3p | cut -d: -f1)
sed -i "${line}s/.*/M : walk(a_l(lambda x:l.(office(x)/" "$pairs"
if err=$("$gda" world --world-dir "$tmp/data" 2>&1); then echo "a broken seed pair loaded"; exit 1; fi
grep -q "parser_init_commands.txt:$line:" <<<"$err" || { echo "no file:line for the seed pair: $err"; exit 1; }
cp "$src/data/parsing/parser_init_commands.txt" "$pairs"
: >"$tmp/data/parsing/lex_bare_nouns.txt"
if err=$("$gda" world --world-dir "$tmp/data" 2>&1); then echo "an empty seed lexicon loaded"; exit 1; fi
grep -q "lex_bare_nouns.txt: no lexical entries" <<<"$err" || { echo "unclear error: $err"; exit 1; }
cp "$src/data/parsing/lex_bare_nouns.txt" "$tmp/data/parsing/lex_bare_nouns.txt"
# The default Initial's own entries (data/parsing/lex_initial.txt) too.
echo 'beside :- N/NP\N : lambda P:<l,t>.(adjacent(P' >>"$tmp/data/parsing/lex_initial.txt"
initial_line=$(wc -l <"$tmp/data/parsing/lex_initial.txt")
if err=$("$gda" world --world-dir "$tmp/data" 2>&1); then echo "a broken lex_initial.txt loaded"; exit 1; fi
grep -q "lex_initial.txt:$initial_line:" <<<"$err" || { echo "no file:line for lex_initial.txt: $err"; exit 1; }
cp "$src/data/parsing/lex_initial.txt" "$tmp/data/parsing/lex_initial.txt"
# And those added after the seed training (data/parsing/lex_after_seed.txt).
echo 'room :- N : location(' >>"$tmp/data/parsing/lex_after_seed.txt"
after_line=$(wc -l <"$tmp/data/parsing/lex_after_seed.txt")
if err=$("$gda" world --world-dir "$tmp/data" 2>&1); then echo "a broken lex_after_seed.txt loaded"; exit 1; fi
grep -q "lex_after_seed.txt:$after_line:" <<<"$err" || { echo "no file:line for lex_after_seed.txt: $err"; exit 1; }
cp "$src/data/parsing/lex_after_seed.txt" "$tmp/data/parsing/lex_after_seed.txt"
rm "$tmp/data/ispy32/features/press-haptics.csv"
if err=$("$gda" world --world-dir "$tmp/data" 2>&1); then echo "16 contexts were accepted"; exit 1; fi
grep -q "press-haptics.csv: feature file missing" <<<"$err" || { echo "unclear error: $err"; exit 1; }

# The HIT's words and limits (hits/hit_text.json) are checked too, naming the file.
grep -qF "hit text: inputs up to" <<<"$out" || { echo "no hit text line in: $out"; exit 1; }
cp -r "$src/hits" "$tmp/hits"
chmod -R u+w "$tmp/hits"
sed -i 's/"max_input_chars": [0-9]*/"max_input_chars": 0/' "$tmp/hits/hit_text.json"
if err=$("$gda" world --hits-dir "$tmp/hits" 2>&1); then echo "a broken hit_text.json loaded"; exit 1; fi
grep -qF "$tmp/hits/hit_text.json: limits.max_input_chars" <<<"$err" || { echo "unclear hit text error: $err"; exit 1; }
echo "ok"
