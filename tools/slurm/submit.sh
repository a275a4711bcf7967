#!/usr/bin/env bash
# Submits a frame range to Slurm as a job array: N tasks, each rendering (or exporting) one of N
# contiguous parts, and for a render with --video a join job that starts once every task succeeded.
#
#   tools/slurm/submit.sh render|export PROJECT --frames A-B --tasks N -o OUT_DIR
#       [--video OUT.mp4|OUT.gif] [--size WxH] [--threads K] [--sketchform PATH] [--logs DIR]
#       [-- SBATCH_OPTION...]
#
#   PROJECT           the .sketchform file
#   --frames A-B      the frame range (whole frames, A <= B)
#   --tasks N         the array's size, 1 to the number of frames (README.md: how to choose it)
#   -o OUT_DIR        the folder the frames go to: OUT_DIR/<stem>_0001.png (render) or .obj (export)
#   --video OUT       render: also join the frames into OUT.mp4 or OUT.gif (needs ffmpeg on the nodes)
#   --size WxH        render: image size (sketchform's default otherwise: 1280x720)
#   --threads K       worker threads per task (default: the CPUs Slurm gives a task, 1 unless an
#                     SBATCH_OPTION asks for more with --cpus-per-task)
#   --sketchform PATH the executable the nodes run (default: sketchform on PATH)
#   --logs DIR        the tasks' logs (default: OUT_DIR/logs): MODE_<array id>_<task>.log, join_<id>.log
#   -- SBATCH_OPTION  passed to every sbatch call, after the defaults: --partition=..., --time=...,
#                     --account=..., --cpus-per-task=...
#
# Every path is made absolute here: the nodes must see it by the same name (a shared filesystem).
# Prints the job ids and where the logs go. Exit 2 for a wrong command line, 1 when sbatch fails.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
me=$(basename "$0")

bad() {
  echo "$me: $*" >&2
  echo "Try '$me --help'." >&2
  exit 2
}

mode=${1:-}
case "$mode" in
  render | export) shift ;;
  -h | --help)
    awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "${BASH_SOURCE[0]}"
    exit 0
    ;;
  "") bad "say what to submit: render or export" ;;
  *) bad "'$mode' is not render or export" ;;
esac

project='' frames='' tasks='' out_dir='' video='' size='' threads='' sketchform='' logs=''
sbatch_extra=()
# value OPTION "$@": the value of an option given as "--opt VALUE" (the caller shifts twice).
value() {
  if [ $# -lt 2 ] || [ -z "$2" ]; then bad "option $1 needs a value"; fi
  printf '%s' "$2"
}
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) frames=$(value "$@"); shift 2 ;;
    --tasks) tasks=$(value "$@"); shift 2 ;;
    -o | --output) out_dir=$(value "$@"); shift 2 ;;
    --video) video=$(value "$@"); shift 2 ;;
    --size) size=$(value "$@"); shift 2 ;;
    --threads) threads=$(value "$@"); shift 2 ;;
    --sketchform) sketchform=$(value "$@"); shift 2 ;;
    --logs) logs=$(value "$@"); shift 2 ;;
    --frames=* | --tasks=* | --output=* | --video=* | --size=* | --threads=* | --sketchform=* | --logs=*)
      opt=${1%%=*}
      set -- "$opt" "${1#*=}" "${@:2}"
      ;;
    --)
      shift
      sbatch_extra=("$@")
      break
      ;;
    -*) bad "unknown option $1" ;;
    *)
      [ -z "$project" ] || bad "one PROJECT only (got '$project' and '$1')"
      project=$1
      shift
      ;;
  esac
done

[ -n "$project" ] || bad "give the PROJECT file"
if [ ! -f "$project" ] || [ ! -r "$project" ]; then bad "project '$project' is not a readable file"; fi
[ -n "$frames" ] || bad "give the frame range: --frames A-B"
[[ $frames =~ ^([0-9]+)-([0-9]+)$ ]] || bad "--frames $frames: expected A-B, two whole frame numbers"
first=$((10#${BASH_REMATCH[1]}))
last=$((10#${BASH_REMATCH[2]}))
[ "$first" -le "$last" ] || bad "--frames $frames: $first comes after $last"
count=$((last - first + 1))
[ -n "$tasks" ] || bad "give the number of array tasks: --tasks N"
[[ $tasks =~ ^[1-9][0-9]*$ ]] || bad "--tasks $tasks: expected a whole number from 1"
[ "$tasks" -le "$count" ] || bad "--tasks $tasks: more tasks than the $count frames of $frames"
[ -n "$out_dir" ] || bad "give the output folder: -o OUT_DIR"
if [ -n "$video" ]; then
  [ "$mode" = render ] || bad "--video is for render (export writes no video)"
  case "$video" in
    *.mp4 | *.gif) ;;
    *) bad "--video $video: expected a .mp4 or .gif file" ;;
  esac
fi
if [ -n "$size" ]; then
  [ "$mode" = render ] || bad "--size is for render"
  [[ $size =~ ^[1-9][0-9]*x[1-9][0-9]*$ ]] || bad "--size $size: expected WxH, e.g. 1280x720"
fi
if [ -n "$threads" ]; then
  [[ $threads =~ ^[1-9][0-9]*$ ]] || bad "--threads $threads: expected a whole number from 1"
fi
if [ -z "$sketchform" ]; then
  sketchform=$(command -v sketchform) || bad "no sketchform on PATH: name it with --sketchform PATH"
fi
if [ ! -f "$sketchform" ] || [ ! -x "$sketchform" ]; then
  bad "--sketchform $sketchform is not an executable file"
fi

if ! command -v sbatch >/dev/null; then
  echo "$me: sbatch is not on PATH: run this where Slurm's client commands are (a cluster's login" \
    "node; on Debian: apt-get install slurm-client, with the cluster's slurm.conf)" >&2
  exit 1
fi

sketchform=$(realpath "$sketchform")
project=$(realpath "$project")
out_dir=$(realpath -m "$out_dir")
logs=$(realpath -m "${logs:-$out_dir/logs}")
mkdir -p "$out_dir" "$logs" # Slurm opens the logs but does not make their folder
sketchform_options=()
[ -z "$size" ] || sketchform_options+=(--size "$size")
if [ -n "$video" ]; then
  video=$(realpath -m "$video")
  mkdir -p "$(dirname "$video")"
fi

# The settings that are not paths travel in the environment (--export=ALL, sbatch's usual default made
# explicit against a site's SBATCH_EXPORT), paths as arguments: --export=NAME=VALUE would split a path
# at its commas.
# submit WHAT SBATCH_ARGS...: sbatch --parsable, the job id printed; exits 1 with sbatch's error.
submit() {
  local what=$1 reply
  shift
  if ! reply=$(sbatch --parsable --export=ALL "$@"); then
    echo "$me: sbatch refused the $what job (its message is above)" >&2
    exit 1
  fi
  reply=${reply%%;*} # "ID" or "ID;CLUSTER"
  [[ $reply =~ ^[0-9]+$ ]] || { echo "$me: sbatch answered '$reply', not a job id" >&2; exit 1; }
  printf '%s' "$reply"
}

array_id=$(SKETCHFORM=$sketchform TASKS=$tasks THREADS=$threads \
  submit "$mode array" --array="1-$tasks" --job-name="sketchform-$mode" \
  --output="$logs/${mode}_%A_%a.log" ${sbatch_extra[@]+"${sbatch_extra[@]}"} \
  "$here/$mode.sbatch" "$project" "$frames" "$out_dir" "${sketchform_options[@]}")
low=$((count / tasks))
high=$(((count + tasks - 1) / tasks))
each=$low
[ "$low" = "$high" ] || each="$low-$high"
what="frames"
[ "$mode" = render ] || what="OBJ files"
echo "$mode array: job $array_id, tasks 1-$tasks ($each frames each) of frames $frames of $project;" \
  "$what into $out_dir/"
log_list="$logs/${mode}_${array_id}_<task>.log"
watch=$array_id
cancel=$array_id
if [ -n "$video" ]; then
  if ! join_id=$(SKETCHFORM=$sketchform submit join --job-name=sketchform-join \
    --output="$logs/join_%j.log" --dependency="afterok:$array_id" --kill-on-invalid-dep=yes \
    ${sbatch_extra[@]+"${sbatch_extra[@]}"} "$here/join.sbatch" "$project" "$frames" "$out_dir" "$video"); then
    echo "$me: the array (job $array_id) is submitted, the join job is not" >&2
    exit 1
  fi
  echo "join: job $join_id, starts once every task of job $array_id succeeded; video $video"
  log_list+=", $logs/join_${join_id}.log"
  watch+=",$join_id"
  cancel+=" $join_id"
fi
echo "logs: $log_list"
echo "follow: squeue -j $watch    cancel: scancel $cancel    resume: run this command again"
