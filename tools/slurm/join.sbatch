#!/usr/bin/env bash
# The job that joins the frames an array of render.sbatch tasks drew into one video. Submit it to
# start once every task succeeded: sbatch --dependency=afterok:ARRAY_JOB_ID (and
# --kill-on-invalid-dep=yes, so that a failed task cancels it instead of leaving it pending).
# It fails (exit 1), naming them, when some frames are missing; the video is byte for byte the one
# `sketchform render PROJECT --frames FRAMES -o VIDEO` makes on one machine.
#
#   sbatch --dependency=afterok:ID join.sbatch PROJECT FRAMES OUT_DIR VIDEO [SKETCHFORM_OPTION...]
#   (tools/slurm/submit.sh ... --video VIDEO does this; see README.md beside this file)
#
# Arguments (each falls back on the environment variable of the same name):
#   PROJECT, FRAMES, OUT_DIR  as given to render.sbatch
#   VIDEO                     the .mp4 or .gif to write (ffmpeg must be on the node's PATH)
#   SKETCHFORM_OPTION         passed on to `sketchform render`
# Environment only:
#   SKETCHFORM  the sketchform executable (default: sketchform on PATH)
#
# The #SBATCH lines are defaults; sbatch's command line (and so submit.sh) overrides them.
#SBATCH --job-name=sketchform-join
#SBATCH --output=%x_%j.log
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail

project=${1:-${PROJECT:-}}
frames=${2:-${FRAMES:-}}
out_dir=${3:-${OUT_DIR:-}}
video=${4:-${VIDEO:-}}
shift $(($# < 4 ? $# : 4))
if [ -z "$project" ] || [ -z "$frames" ] || [ -z "$out_dir" ] || [ -z "$video" ]; then
  echo "join.sbatch: give PROJECT FRAMES OUT_DIR VIDEO (as arguments or environment variables)" >&2
  exit 2
fi
sketchform=${SKETCHFORM:-sketchform}

echo "join.sbatch: frames $frames of $project from ${out_dir%/}/ into $video, on $(hostname)," \
  "job ${SLURM_JOB_ID:-?}"
exec "$sketchform" render "$project" --frames "$frames" -o "${out_dir%/}/" --join "$video" "$@"
