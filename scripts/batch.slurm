#!/bin/bash
# batch.slurm - scripts/batch on a Slurm cluster: one survey per array task.
#
#   n=$(wc -l < surveys.txt)
#   sbatch --array=1-$n scripts/batch.slurm JOB.pave surveys.txt rows/ [-D NAME=VALUE]...
#   # when the array has finished:
#   scripts/batch --merge $(ls -v rows/*.csv) > network.csv   (task order)
#
# Task i runs `pave -q -D FILE=<line i of surveys.txt> JOB.pave` and writes
# its rows to rows/i.csv (its errors to rows/i.err); further arguments (-D
# NAME=VALUE) go to pave as they are; the merge keeps the
# first header once. Resubmitting with --array=LIST re-runs only those tasks.
#SBATCH --job-name=pave-batch
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=/dev/null
set -eu
job=${1:?usage: sbatch --array=1-N batch.slurm JOB.pave LIST OUTDIR}
list=${2:?list of surveys, one a line}
outdir=${3:?folder for the rows}
shift 3
i=${SLURM_ARRAY_TASK_ID:?not an array task (sbatch --array=1-N)}
: "${PAVE:=pave}"
survey=$(sed -n "${i}p" "$list")
[ -n "$survey" ] || { echo "batch.slurm: $list has no line $i" >&2; exit 1; }
mkdir -p "$outdir"
"$PAVE" -q -D FILE="$survey" "$@" "$job" > "$outdir/$i.csv.tmp" 2> "$outdir/$i.err"
mv "$outdir/$i.csv.tmp" "$outdir/$i.csv"
