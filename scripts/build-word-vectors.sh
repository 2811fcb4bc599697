#!/bin/sh
# Rebuilds data/vectors/wordnet.bin (the parser's default word vectors) from
# the WordNet database of Debian's wordnet-base package.
# Usage: scripts/build-word-vectors.sh [BUILD_DIR]
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
[ -d /usr/share/wordnet ] || { echo "install wordnet-base first (apt-get install wordnet-base)" >&2; exit 1; }
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target gda_build_word_vectors
"$build/bench/parser/gda_build_word_vectors" /usr/share/wordnet "$root/data/vectors/wordnet.bin"
