#!/usr/bin/env bash
# deploy/slurm/retrain.sbatch on a real single-node Slurm (Debian's slurm-wlm
# and munge: munged, slurmctld -D and slurmd -D on 127.0.0.1, configs in a
# temp dir, no accounting): the array of 4 shards and the dependent merge over
# an imported phase write the snapshot the one-machine gda retrain writes
# (same content id).
set -euo pipefail
gda="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
for p in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$p" >/dev/null || [ -x "/usr/sbin/$p" ] \
    || { echo "SKIP: $p not installed (slurm-wlm, munge: scripts/install-deps.sh)"; exit 77; }
done
export PATH="$PATH:/usr/sbin"
t=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$t"
}
trap cleanup EXIT
logs() { tail -n 20 "$t"/*.log "$t"/work/*.log 2>/dev/null || true; }

mungekey --create --keyfile "$t/munge.key"
munged -F -f --key-file="$t/munge.key" --socket="$t/munge.sock" --pid-file="$t/munged.pid" \
  --seed-file="$t/munged.seed" --log-file="$t/munged.log" >"$t/munged.out.log" 2>&1 &
pids+=($!)
read -r ctld_port slurmd_port < <(python3 -c "
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(('127.0.0.1', 0))
print(*[x.getsockname()[1] for x in s])")
node=$(hostname -s)
mkdir -p "$t/state" "$t/spool"
cat >"$t/slurm.conf" <<CONF
ClusterName=gdatest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$t/munge.sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/slurmctld.log
SlurmdLogFile=$t/slurmd.log
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=500 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$t/slurm.conf"
for _ in $(seq 50); do [ -S "$t/munge.sock" ] && break; sleep 0.1; done
slurmctld -D -f "$SLURM_CONF" >"$t/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" >"$t/slurmd.out.log" 2>&1 &
pids+=($!)
for i in $(seq 150); do
  [ "$(sinfo -h -o %t 2>/dev/null)" = idle ] && break
  [ "$i" = 150 ] && { logs; echo "the Slurm node never became idle"; exit 1; }
  sleep 0.2
done

# A real imported phase, retrained on one machine and as 4 shards + merge.
"$gda" import-study "$root/tests/fixtures/study/icra2019/fold0/train" "$root/tests/fixtures/study/icra2019/init" \
  "$root/tests/fixtures/study/v2/fold2/train" --phase p --data-dir "$t/d" >/dev/null 2>&1
# A saved base (as a phase serves it): --base seed would retrain the Initial parser in every job.
"$gda" snapshot seed --out "$t/initial" >/dev/null 2>&1
flags=(--from p --base "$t/initial" --epochs 2 --validation-share 0 --search-max-millis 0)
"$gda" retrain --data-dir "$t/d" "${flags[@]}" --out "$t/one" --json >/dev/null 2>&1
"$root/deploy/slurm/retrain.sbatch" submit --data-dir "$t/d" --work "$t/work" --out "$t/merged" --shards 4 \
  --gda "$gda" -- "${flags[@]}" | tee "$t/submit"
merge=$(sed -n 's/.* and merge \([0-9]*\) .*/\1/p' "$t/submit")
for i in $(seq 300); do
  [ -z "$(squeue -h 2>/dev/null)" ] && break
  [ "$i" = 300 ] && { squeue; logs; echo "jobs still queued after 60 s"; exit 1; }
  sleep 0.2
done
scontrol show job "$merge" | grep -q "JobState=COMPLETED" || { scontrol show job "$merge"; logs; echo "the merge did not complete"; exit 1; }
[ "$(ls "$t/work/partials" | grep -c '^shard-[0-3]-of-4.json$')" = 4 ] || { ls "$t/work/partials"; echo "not 4 partials"; exit 1; }
id() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['id'])" "$1/manifest.json"; }
[ "$(id "$t/merged")" = "$(id "$t/one")" ] || { echo "Slurm wrote $(id "$t/merged"), one machine $(id "$t/one")"; exit 1; }
grep -q '"merged_shards": 4' "$t/merged/manifest.json" || { echo "the snapshot is not the merge's"; exit 1; }
echo "ok: 4 Slurm shards + merge = one-machine snapshot $(id "$t/one")"
