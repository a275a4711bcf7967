#!/usr/bin/env bash
# One task of a Slurm job array that renders a frame range: task I of N draws the I-th of N
# contiguous parts of the range into OUT_DIR/<stem>_0001.png ... Frames already there are skipped, so
# submitting the same array again finishes what a failed or cancelled one left undone.
#
#   sbatch --array=1-N render.sbatch PROJECT FRAMES OUT_DIR [SKETCHFORM_OPTION...]
#   (tools/slurm/submit.sh does this, with log paths and the join job; see README.md beside this file)
#
# Arguments (each falls back on the environment variable of the same name, which sbatch passes on
# from the submitting shell, or sets with --export=ALL,NAME=VALUE):
#   PROJECT             the .sketchform file, by a path every node can read
#   FRAMES              A-B, the whole range (every task is given the same one)
#   OUT_DIR             the folder of frame PNGs, on a filesystem every node shares
#   SKETCHFORM_OPTION   passed on to `sketchform render`: --size WxH, --camera VIEW, --device NAME ...
# Environment only:
#   SKETCHFORM  the sketchform executable (default: sketchform on PATH)
#   TASKS       N, the number of parts (default: SLURM_ARRAY_TASK_COUNT). Set it when resubmitting only
#               some tasks (--array=3,7 counts 2 tasks, but they are parts 3 and 7 of the original N)
#   THREADS     worker threads (default: the CPUs Slurm gave the task)
#
# The #SBATCH lines are defaults; sbatch's command line (and so submit.sh) overrides them. %x is the
# job name, %A the array's job id, %a the task. Slurm does not create the log folder: this one logs
# into the folder sbatch was run from.
#SBATCH --job-name=sketchform-render
#SBATCH --output=%x_%A_%a.log
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail

project=${1:-${PROJECT:-}}
frames=${2:-${FRAMES:-}}
out_dir=${3:-${OUT_DIR:-}}
shift $(($# < 3 ? $# : 3))
if [ -z "$project" ] || [ -z "$frames" ] || [ -z "$out_dir" ]; then
  echo "render.sbatch: give PROJECT FRAMES OUT_DIR (as arguments or environment variables)" >&2
  exit 2
fi
task=${SLURM_ARRAY_TASK_ID:-}
tasks=${TASKS:-${SLURM_ARRAY_TASK_COUNT:-}}
if [ -z "$task" ] || [ -z "$tasks" ]; then
  echo "render.sbatch: not a job-array task: submit with sbatch --array=1-N" >&2
  exit 2
fi
# SLURM_JOB_CPUS_PER_NODE reads "2" or, across nodes, "2(x3)": the leading count is this node's.
cpus=${SLURM_CPUS_PER_TASK:-${SLURM_JOB_CPUS_PER_NODE:-1}}
threads=${THREADS:-${cpus%%[!0-9]*}}
sketchform=${SKETCHFORM:-sketchform}

echo "render.sbatch: part $task of $tasks of frames $frames of $project into ${out_dir%/}/," \
  "threads $threads, on $(hostname), job ${SLURM_JOB_ID:-?}"
exec "$sketchform" render "$project" --frames "$frames" --chunk "$task/$tasks" --skip-existing \
  -o "${out_dir%/}/" --threads "$threads" "$@"
