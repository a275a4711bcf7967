#!/usr/bin/env bash
# tools/slurm on a real Slurm cluster: one node, started from Debian's packages in a temporary folder
# (munged with a generated key, slurmctld and slurmd in the foreground on ports free at the time, no
# systemd, no accounting). Through tools/slurm/submit.sh it renders assets/run_cycle.sketchform as an
# array of 4 tasks plus the join job, resumes after a frame is deleted, and exports as an array of 2;
# the frames, the video and the OBJ files must equal one run on this machine byte for byte, every job
# must end COMPLETED with exit 0, and the logs must be where tools/slurm/README.md says. Everything it
# started is stopped on the way out, and checked to be gone. A cluster that does not start is a
# failure, with the reason and the daemons' logs: never a skip.
#   bash tests/slurm/slurm_cluster_test.sh SKETCHFORM_EXE SOURCE_DIR
# Needs munge, slurmctld, slurmd and slurm-client (cmake/install-deps.sh), and root: slurmd starts
# jobs as their owner.
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: $0 SKETCHFORM_EXE SOURCE_DIR" >&2
  exit 2
fi
sketchform=$(realpath "$1")
src=$(realpath "$2")
project=$src/assets/run_cycle.sketchform
submit=$src/tools/slurm/submit.sh
frames=1-12
size=160x90

say() { echo "slurm test: $*"; }
fail() {
  echo "slurm test: FAIL: $*" >&2
  exit 1
}

[ -x "$sketchform" ] || fail "$1 is not an executable"
if [ ! -f "$project" ] || [ ! -f "$submit" ]; then fail "$2 is not Sketchform's source folder"; fi
for tool in mungekey munged munge unmunge slurmctld slurmd sbatch scontrol sinfo squeue scancel; do
  command -v "$tool" >/dev/null ||
    fail "$tool is missing: install munge, slurmctld, slurmd and slurm-client (bash cmake/install-deps.sh)"
done
[ "$(id -u)" -eq 0 ] || fail "run as root: slurmd starts each job as its owner, which takes root"

# A Slurm job or site environment around this test would steer the client commands elsewhere.
while read -r name; do unset "$name"; done < <(compgen -e | grep -E '^(SLURM|SBATCH|SALLOC|SRUN|SQUEUE|SINFO)_' || true)

# munged refuses a socket whose folder others cannot enter, and a socket path is at most 107 bytes.
base=${TMPDIR:-/tmp}
[ ${#base} -le 60 ] && [ -d "$base" ] && [ -w "$base" ] || base=/tmp
tmp=$(mktemp -d "$base/sketchform-slurm.XXXXXX")
chmod 711 "$tmp"
export SLURM_CONF=$tmp/slurm.conf

started=() # "pid name" of each daemon, in the order they were started
before_steps=$(pgrep -x slurmstepd || true)

dump_logs() {
  local f
  # A daemon's .out is its stderr: only what it said before it opened its log, when the log is empty.
  for f in "$tmp"/*.out "$tmp"/*.log "$tmp"/*/logs/*.log "$tmp"/export-logs/*.log; do
    [ -s "$f" ] || continue
    [[ $f != *.out || ! -s ${f%.out}.log ]] || continue
    echo "----- ${f#"$tmp"/} (last 40 lines)"
    tail -n 40 "$f"
  done >&2
}

# ours: the processes this test started that still run (zombies count as ended). A slurmstepd is ours
# only if it was not there before and its environment names our slurm.conf (our slurmd started it with
# SLURM_CONF exported): on a machine that is itself a Slurm node, another job's step is left alone.
ours() {
  local pid
  for pid in $(pgrep -f -- "$tmp") $(comm -13 <(echo "$before_steps" | sort) <(pgrep -x slurmstepd | sort)); do
    if [ "$(ps -o comm= -p "$pid" 2>/dev/null)" = slurmstepd ] &&
      ! { tr '\0' '\n' <"/proc/$pid/environ"; } 2>/dev/null | grep -qxF "SLURM_CONF=$SLURM_CONF"; then
      continue
    fi
    case "$(ps -o stat= -p "$pid" 2>/dev/null)" in
      "" | Z*) ;;
      *) echo "$pid" ;;
    esac
  done
}

cleanup() {
  local status=$? i pid name left
  set +e
  # No signal may cut the shutdown short (writing to a closed pipe would, again and again): it is
  # bounded, about 20 s at worst.
  trap - EXIT
  trap '' HUP INT PIPE TERM
  [ "$status" -eq 0 ] || dump_logs
  # Jobs first (their slurmstepd outlives slurmd otherwise), then the daemons in reverse order.
  # (Only once slurmctld was started: without a slurm.conf the client commands spend a minute
  # looking for a controller in DNS.)
  if [[ "${started[*]}" == *slurmctld* ]] && squeue -h >/dev/null 2>&1; then
    # shellcheck disable=SC2046 # one id a word
    scancel --quiet $(squeue -h -o %A | sort -u) 2>/dev/null
    for _ in $(seq 100); do
      [ -z "$(squeue -h 2>/dev/null)" ] && break
      sleep 0.1
    done
  fi
  for ((i = ${#started[@]} - 1; i >= 0; i--)); do
    read -r pid name <<<"${started[i]}"
    kill -TERM "$pid" 2>/dev/null
    for _ in $(seq 100); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then
      echo "slurm test: $name (pid $pid) ignored SIGTERM for 10 s: killed" >&2
      kill -KILL "$pid" 2>/dev/null
      status=1
    fi
    wait "$pid" 2>/dev/null
  done
  # Nothing of ours may be left: no process naming the temporary folder (the daemons, job scripts,
  # sketchform) and no slurmstepd that was not there before. A step's slurmstepd ends a moment after
  # its job, and an exited one is a zombie until init reaps it: both are given 5 s.
  for _ in $(seq 50); do
    left=$(ours)
    [ -z "$left" ] && break
    sleep 0.1
  done
  for pid in $left; do
    echo "slurm test: still running after shutdown: $(ps -o pid=,args= -p "$pid")" >&2
    kill -KILL "$pid" 2>/dev/null
    status=1
  done
  if [ "$status" -eq 0 ]; then
    rm -rf "$tmp"
  else
    echo "slurm test: FAILED (exit $status); its cluster's files are kept in $tmp" >&2
  fi
  exit "$status"
}
trap cleanup EXIT
# A signal that would end bash without its EXIT trap (Ctrl-C, a timeout's SIGTERM, a closed terminal or
# pipe: `... | head`) ends it through exit instead, so that the cluster is still stopped.
trap 'exit 129' HUP
trap 'exit 130' INT
trap 'exit 141' PIPE
trap 'exit 143' TERM

# start NAME COMMAND...: runs a daemon in the foreground, in the background of this script, its
# output in $tmp/NAME.out.
start() {
  local name=$1
  shift
  "$@" >"$tmp/$name.out" 2>&1 &
  started+=("$! $name")
}
# alive NAME: fails the test, with the daemon's exit status, when it has stopped.
alive() {
  local entry pid name rc
  for entry in "${started[@]}"; do
    read -r pid name <<<"$entry"
    if [ "$name" = "$1" ] && ! kill -0 "$pid" 2>/dev/null; then
      rc=0
      wait "$pid" || rc=$?
      fail "$name exited (status $rc) while starting: its output and log are below"
    fi
  done
}
# free_port: a TCP port nothing listens on now (bash's /dev/tcp connects only when one does).
free_port() {
  local port
  for _ in $(seq 100); do
    port=$((20000 + RANDOM % 40000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null && [ "$port" != "${1:-}" ]; then
      echo "$port"
      return
    fi
  done
  fail "no free TCP port found in 100 tries"
}

t0=$SECONDS

# munge: its own key, socket, pid, log and seed files. As root munged needs no --force here; it checks
# that the key is private and the socket's folder is not writable by others. --origin: the origin
# address is otherwise the host name's, which need not resolve.
say "starting munged, slurmctld and slurmd in $tmp"
mungekey --create --keyfile="$tmp/munge.key" >"$tmp/mungekey.out" 2>&1 || {
  dd if=/dev/urandom of="$tmp/munge.key" bs=1 count=1024 status=none
}
chmod 0400 "$tmp/munge.key"
socket=$tmp/munge.sock
start munged munged --foreground --socket="$socket" --key-file="$tmp/munge.key" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" \
  --origin=127.0.0.1
for _ in $(seq 100); do
  alive munged
  munge -n -S "$socket" 2>/dev/null | unmunge -S "$socket" >/dev/null 2>&1 && break
  sleep 0.1
done
munge -n -S "$socket" 2>/dev/null | unmunge -S "$socket" >/dev/null 2>&1 ||
  fail "munged did not answer on $socket within 10 s"

# One node, named localhost so that the machine's own host name (which may be odd, or resolve
# nowhere) plays no part; its CPUs, cores and memory as slurmd finds them (more than the machine has
# would drain the node). cons_tres with CR_Core gives a task one core, so 2 tasks run at once on 2.
node_hw=$(slurmd -C | sed -n '1s/^NodeName=[^ ]* //p') || fail "slurmd -C failed"
[ -n "$node_hw" ] || fail "slurmd -C printed no node description"
ctld_port=$(free_port)
slurmd_port=$(free_port "$ctld_port")
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$SLURM_CONF" <<EOF
ClusterName=sketchform-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
# finished jobs stay visible to scontrol this long: the checks read their state and exit code
MinJobAge=600
NodeName=localhost NodeHostname=localhost NodeAddr=127.0.0.1 $node_hw State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
# slurmd 22.05 initialises its cgroup plugin even with proctrack/linuxproc and task/none (no job is put
# in a cgroup here) and, as CgroupPlugin is autodetect by default, ends at once ("cgroup filesystem not
# mounted in /sys/fs/cgroup/") where the version cannot be told from the mount there: in a chroot into
# which only /proc, /dev and /tmp were mounted (a CI's fresh root), or a container without /sys. There
# the plugin is named (cgroup.conf, read from beside slurm.conf): cgroup/v1 loads without any cgroup
# mounted, and nothing else here uses it. (Mounting sysfs and cgroups for slurmd alone would take a mount
# namespace, and from inside a chroot whose root is not a mount point it cannot be made private: mounts on
# its /sys would reach the machine wherever / is a shared mount, as systemd makes it.) Where the mount
# is there, nothing changes. Without /sys hwloc says so on stderr and counts the CPUs without reading
# their topology, for slurmd -C above as for slurmd, so the node is still the one slurmd finds.
cgroup_fs=$(stat -f -c %T /sys/fs/cgroup/ 2>/dev/null || true)
if [ "$cgroup_fs" != cgroup2fs ] &&
  ! { [ "$cgroup_fs" = tmpfs ] && [[ "$(stat -f -c %T /sys/fs/cgroup/systemd/ 2>/dev/null)" == cgroup*fs ]]; }; then
  echo "CgroupPlugin=cgroup/v1" >"$tmp/cgroup.conf"
  say "no cgroup file system at /sys/fs/cgroup (${cgroup_fs:-not even /sys/fs/cgroup}): slurmd's cgroup plugin is set to cgroup/v1 in $tmp/cgroup.conf"
fi
start slurmctld slurmctld -D -f "$SLURM_CONF"
start slurmd slurmd -D -f "$SLURM_CONF" -N localhost
state=
deadline=$((SECONDS + 60))
while [ "$SECONDS" -lt "$deadline" ]; do
  alive slurmctld
  alive slurmd
  state=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.1
done
if [ "$state" != idle ]; then
  scontrol show node localhost >&2 || true
  fail "the node is '${state:-unknown to slurmctld}', not idle, 60 s after starting the daemons"
fi
say "cluster up in $((SECONDS - t0)) s (node: $node_hw)"

# job_ids SUBMIT_OUTPUT WHAT: the id submit.sh printed on its line "WHAT: job ID, ...".
job_id() {
  local id
  id=$(sed -n "s/^$2: job \([0-9][0-9]*\),.*/\1/p" <<<"$1")
  [ -n "$id" ] || fail "submit.sh printed no '$2: job ID' line: $1"
  echo "$id"
}
# wait_done ID...: until none of the jobs (every task of an array) is pending or running; 60 s at most
# (with the 60 s for the daemons, three of these keep the test inside CTest's 300 s).
wait_done() {
  local id states deadline=$((SECONDS + 60))
  while [ "$SECONDS" -lt "$deadline" ]; do
    states=$(for id in "$@"; do scontrol -o show job "$id"; done | grep -o 'JobState=[A-Z_]*' || true)
    grep -qvE 'JobState=(COMPLETED|FAILED|CANCELLED|TIMEOUT|OUT_OF_MEMORY|NODE_FAIL|BOOT_FAIL|DEADLINE|PREEMPTED)$' \
      <<<"$states" || return 0
    sleep 0.1
  done
  squeue >&2
  fail "jobs $* still not finished after 60 s"
}
# check_completed ID COUNT WHAT: job ID has COUNT records (array tasks), each COMPLETED with exit 0.
check_completed() {
  local records record ok
  records=$(scontrol -o show job "$1")
  ok=$(grep -c 'JobState=COMPLETED .* ExitCode=0:0 ' <<<"$records" || true)
  if [ "$ok" -ne "$2" ]; then
    while read -r record; do
      grep -oE '(^JobId|ArrayTaskId|JobState|Reason|ExitCode)=[^ ]*' <<<"$record" | paste -sd ' ' >&2
    done <<<"$records"
    fail "$3 (job $1): $ok of $2 records COMPLETED with exit code 0:0"
  fi
}
# same_files DIR_A DIR_B PATTERN: the files matching PATTERN are the same names in both, byte for byte.
same_files() {
  local a b
  a=$(cd "$1" && find . -maxdepth 1 -type f -name "$3" | sort)
  b=$(cd "$2" && find . -maxdepth 1 -type f -name "$3" | sort)
  [ -n "$a" ] || fail "no $3 files in $1"
  [ "$a" = "$b" ] || fail "$1 and $2 hold different $3 files: $(diff <(echo "$a") <(echo "$b") | tr '\n' ' ')"
  for f in $a; do
    cmp -s "$1/$f" "$2/$f" || fail "${f#./} differs between $1 and $2"
  done
  echo "$a" | wc -l
}
# has_log FILE: the log exists and holds the wrapper script's first line.
has_log() {
  [ -s "$1" ] || fail "no log at $1 (tools/slurm/README.md says the logs go there)"
  grep -q '\.sbatch: ' "$1" || fail "log $1 lacks the job script's opening line: $(head -c 400 "$1")"
}

# Render: 4 tasks of 3 frames, and the video joined after them.
t1=$SECONDS
out=$(bash "$submit" render "$project" --frames "$frames" --tasks 4 -o "$tmp/array" \
  --video "$tmp/array.mp4" --size "$size" --sketchform "$sketchform") || fail "submit.sh render failed: $out"
echo "$out"
render_id=$(job_id "$out" "render array")
join_id=$(job_id "$out" join)
wait_done "$render_id" "$join_id"
check_completed "$render_id" 4 "the render array"
check_completed "$join_id" 1 "the join job"
say "render array and join done in $((SECONDS - t1)) s"
for task in 1 2 3 4; do has_log "$tmp/array/logs/render_${render_id}_$task.log"; done
has_log "$tmp/array/logs/join_$join_id.log"

"$sketchform" render "$project" --frames "$frames" --size "$size" -o "$tmp/single/" >/dev/null
"$sketchform" render "$project" --frames "$frames" --size "$size" -o "$tmp/single.mp4" >/dev/null
n=$(same_files "$tmp/single" "$tmp/array" '*.png')
[ "$n" -eq 12 ] || fail "expected the 12 frames of $frames, found $n"
cmp "$tmp/single.mp4" "$tmp/array.mp4" || fail "the joined video differs from one run's"
say "12 frames and the video equal one run's"

# Resume: with frame 5 gone, the same array again draws only that frame (the others are skipped).
rm "$tmp/array/run_cycle_0005.png"
out=$(bash "$submit" render "$project" --frames "$frames" --tasks 4 -o "$tmp/array" --size "$size" \
  --sketchform "$sketchform") || fail "submit.sh render (resume) failed: $out"
resume_id=$(job_id "$out" "render array")
wait_done "$resume_id"
check_completed "$resume_id" 4 "the resumed render array"
same_files "$tmp/single" "$tmp/array" '*.png' >/dev/null
grep -q 'wrote 1 frame' "$tmp/array/logs/render_${resume_id}_2.log" ||
  fail "resuming: task 2 did not draw just the missing frame 5: $(cat "$tmp/array/logs/render_${resume_id}_2.log")"
skipped=$(grep -l 'wrote no frames' "$tmp/array/logs/render_${resume_id}"_[134].log | wc -l)
[ "$skipped" -eq 3 ] || fail "resuming: $skipped of tasks 1, 3 and 4 skipped their complete parts, not 3"
say "a resubmitted array drew only the missing frame"

# Export: 2 tasks of 6 frames, logs in a folder of their own.
t1=$SECONDS
out=$(bash "$submit" export "$project" --frames "$frames" --tasks 2 -o "$tmp/export" --logs "$tmp/export-logs" \
  --sketchform "$sketchform") || fail "submit.sh export failed: $out"
echo "$out"
export_id=$(job_id "$out" "export array")
wait_done "$export_id"
check_completed "$export_id" 2 "the export array"
for task in 1 2; do has_log "$tmp/export-logs/export_${export_id}_$task.log"; done
"$sketchform" export "$project" --frames "$frames" -o "$tmp/single-export/" >/dev/null
n=$(same_files "$tmp/single-export" "$tmp/export" '*.obj')
[ "$n" -eq 12 ] || fail "expected 12 OBJ files, found $n"
same_files "$tmp/single-export" "$tmp/export" '*.mtl' >/dev/null
say "export array done in $((SECONDS - t1)) s; 12 OBJ and MTL files equal one run's"

say "passed in $((SECONDS - t0)) s"
