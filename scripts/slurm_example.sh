#!/usr/bin/env bash
# Beyond one machine, for real (issue #23): a one-node Slurm on this machine runs the shipped presets as
# an array of 4 --shard tasks, their reports are merged, and the merge is compared with one unsharded
# run of the same presets. Not part of .ci/run: it installs Debian's slurm-wlm and munge and starts
# their daemons (as root), each with a configuration of its own in a private folder, stopped at the end.
#   scripts/slurm_example.sh [BUILD_DIR]        (default build; prints the figures docs/testing.md quotes)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=$(cd "${1:-build}" && pwd)
program=$build/playground
[ -x "$program" ] || { echo "slurm_example: no $program (scripts/setup.sh build)" >&2; exit 1; }
[ "$(id -u)" = 0 ] || { echo "slurm_example: run as root: it starts slurmctld, slurmd and munged" >&2; exit 1; }

# Slurm 22.05 and munge from Debian.
need=()
for p in slurm-wlm munge; do dpkg -s "$p" > /dev/null 2>&1 || need+=("$p"); done
if [ ${#need[@]} -gt 0 ]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${need[@]}" > /dev/null
fi

work=$(mktemp -d /tmp/shader-playground-slurm-XXXXXX)
chmod 755 "$work"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  wait 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

# munge: a key and a socket of our own, so a machine's own munge (if any) is left alone.
mkdir -p "$work/munge"
chown munge:munge "$work/munge"
chmod 700 "$work/munge"
dd if=/dev/urandom bs=1 count=1024 of="$work/munge/munge.key" status=none
chown munge:munge "$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
socket=$work/munge/munge.socket
runuser -u munge -- munged --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/seed" --force
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || { cat "$work/munge/munged.log" >&2; echo "slurm_example: munged did not start" >&2; exit 1; }
pids+=("$(cat "$work/munge/munged.pid")")

# One node: this machine, all its cores, one partition.
host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$work/spool/ctld" "$work/spool/d" "$work/log"
cat > "$work/slurm.conf" <<EOF
ClusterName=playground
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$work/spool/ctld
SlurmdSpoolDir=$work/spool/d
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=playground Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  [ -s "$work/slurmctld.pid" ] && [ -s "$work/slurmd.pid" ] && sinfo -h -o %T 2> /dev/null | grep -q -e idle -e mix && break
  sleep 0.2
done
[ -s "$work/slurmctld.pid" ] && pids+=("$(cat "$work/slurmctld.pid")")
[ -s "$work/slurmd.pid" ] && pids+=("$(cat "$work/slurmd.pid")")
sinfo -h -o %T | grep -q -e idle -e mix || {
  tail -20 "$work/log/slurmctld.log" "$work/log/slurmd.log" >&2
  echo "slurm_example: the node did not come up" >&2
  exit 1
}
echo "slurm_example: $(sinfo -h -o '%P %D node(s), %c CPUs, %T') (Slurm $(sinfo -V | cut -d' ' -f2))"

# The array: task i renders shard i/4 of presets/ and writes its report.
out=$work/out
mkdir -p "$out"
chmod 777 "$out"
shards=4
start=$(date +%s.%N)
sbatch --wait --quiet --array=1-$shards --cpus-per-task=1 --output="$work/log/task-%a.log" \
  --chdir="$root" --job-name=shader-playground \
  --wrap="env -u DISPLAY $program --headless --all presets --shard \${SLURM_ARRAY_TASK_ID}/$shards \
          --out-dir $out/shards --report $out/shard-\${SLURM_ARRAY_TASK_ID}.json --width 320 --height 180"
array_seconds=$(echo "$(date +%s.%N) - $start" | bc)
for i in $(seq $shards); do
  [ -s "$out/shard-$i.json" ] || { cat "$work/log/task-$i.log" >&2; echo "slurm_example: task $i wrote no report" >&2; exit 1; }
done
"$program" --merge-reports "$out"/shard-*.json --report "$out/merged.json"

# The same presets in one process, then the comparison: the same entries in the same order.
start=$(date +%s.%N)
env -u DISPLAY "$program" --headless --all presets --out-dir "$out/whole" --report "$out/whole.json" --width 320 --height 180 \
  > /dev/null
whole_seconds=$(echo "$(date +%s.%N) - $start" | bc)
python3 - "$out/merged.json" "$out/whole.json" <<'EOF'
import json, sys
def entries(path):
    r = json.load(open(path))
    return [{k: v for k, v in e.items() if k not in ("seconds", "output")} for e in r["results"]]
merged, whole = entries(sys.argv[1]), entries(sys.argv[2])
if merged != whole:
    sys.exit("slurm_example: the merged report differs from the unsharded run")
print(f"slurm_example: {len(merged)} presets, merged report = unsharded report (entries, order, statuses)")
EOF
# The images too, byte for byte.
different=0
while IFS= read -r png; do
  cmp -s "$png" "$out/whole/${png#"$out/shards/"}" || different=$((different + 1))
done < <(find "$out/shards" -name '*.png')
[ "$different" = 0 ] || { echo "slurm_example: $different images differ" >&2; exit 1; }
printf 'slurm_example: array of %d tasks %.1f s (submit to last task done), one process %.1f s, every image identical\n' \
  "$shards" "$array_seconds" "$whole_seconds"
