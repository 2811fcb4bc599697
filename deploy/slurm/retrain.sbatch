#!/usr/bin/env bash
# gda retrain scaled out on Slurm: an array job of N shards, each running
# round 1's latent-parse search for its share of the pairs (gda retrain
# --shard I/N), and a merge job that starts once every shard succeeded
# (--dependency=afterok) and writes the snapshot (gda retrain --merge), the
# same one, by content id, as a one-machine gda retrain with the same flags.
#
# usage (on a login node, paths on a file system every node sees):
#   deploy/slurm/retrain.sbatch submit --data-dir D --work DIR --out SNAPSHOT --shards N
#                                      [--gda BIN] [-- gda retrain flags: --from P --base B --epochs E ...]
# It backs D's database up into DIR first (gda backup), so every job reads the
# same conversations while the service goes on; each job copies that file to
# its node's local disk ($TMPDIR), since SQLite must not share a file across
# machines. Give the retrain flags a saved --base (gda snapshot seed --out DIR):
# --base seed trains the Initial parser again in every job, with a time bound
# per parse, and on a loaded node it can differ, which the merge refuses; and
# --search-max-millis 0. Prints the two job ids; `squeue` / `sacct` follow them. Partial
# results land in DIR/partials. Extra sbatch options: SBATCH_* environment
# variables (SBATCH_PARTITION, SBATCH_ACCOUNT, ...).
#SBATCH --job-name=gda-retrain
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%A_%a.log
set -euo pipefail

mode=${1:-}
[ $# -gt 0 ] && shift
data_dir="" work="" out="" shards="" gda=${GDA_BIN:-gda}
retrain=()
while [ $# -gt 0 ]; do
  case "$1" in
    --data-dir) data_dir=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --shards) shards=$2; shift 2 ;;
    --gda) gda=$2; shift 2 ;;
    --) shift; retrain=("$@"); break ;;
    *) echo "retrain.sbatch: unknown argument '$1'" >&2; exit 1 ;;
  esac
done
fail() { echo "retrain.sbatch: $*" >&2; exit 1; }

# A node-local copy of the frozen database, as a data dir gda can open.
local_data() {
  local d
  d=$(mktemp -d "${TMPDIR:-/tmp}/gda-retrain-XXXXXX")
  cp "$work/gda.sqlite3" "$d/gda.sqlite3"
  echo "$d"
}

case "$mode" in
  submit)
    [ -n "$data_dir" ] && [ -n "$work" ] && [ -n "$out" ] || fail "submit needs --data-dir D --work DIR --out SNAPSHOT"
    [[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "--shards must be a positive number, got '$shards'"
    [ ! -e "$out" ] || fail "$out exists; snapshots are immutable, choose a new --out"
    command -v sbatch >/dev/null || fail "sbatch not found: run this on a Slurm login node"
    gda=$(command -v "$gda") || fail "no gda binary (give --gda BIN or GDA_BIN)"
    mkdir -p "$work/partials"
    [ -z "$(ls -A "$work/partials")" ] || fail "$work/partials is not empty; give a fresh --work"
    "$gda" backup --data-dir "$data_dir" --out "$work/gda.sqlite3" --json >/dev/null
    self=$(readlink -f "$0")
    common=(--work "$work" --out "$out" --shards "$shards" --gda "$gda" -- "${retrain[@]}")
    array=$(sbatch --parsable --array=0-$((shards - 1)) --chdir="$work" "$self" shard "${common[@]}")
    merge=$(sbatch --parsable --dependency=afterok:"${array%%;*}" --kill-on-invalid-dep=yes --job-name=gda-retrain-merge --output=%x-%j.log \
            --chdir="$work" "$self" merge "${common[@]}")
    echo "submitted shards ${array%%;*} (array 0-$((shards - 1))) and merge ${merge%%;*} -> $out"
    ;;
  shard)
    i=${SLURM_ARRAY_TASK_ID:?shard mode runs as a Slurm array task}
    d=$(local_data)
    trap 'rm -rf "$d"' EXIT
    "$gda" retrain --data-dir "$d" "${retrain[@]}" --threads "${SLURM_CPUS_PER_TASK:-1}" \
      --shard "$i/$shards" --partial-out "$work/partials" --json
    ;;
  merge)
    d=$(local_data)
    trap 'rm -rf "$d"' EXIT
    "$gda" retrain --data-dir "$d" "${retrain[@]}" --threads "${SLURM_CPUS_PER_TASK:-1}" \
      --merge "$work/partials" --out "$out" --json
    ;;
  *) awk 'NR > 1 && /^#/ && !/^#SBATCH/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; [ "$mode" = "-h" ] || [ "$mode" = "--help" ] || exit 1 ;;
esac
