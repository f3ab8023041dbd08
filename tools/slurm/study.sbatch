#!/bin/bash
# A design study on a Slurm cluster: rank 0 runs the study and writes the project file, every
# other rank evaluates closed loops (README, "Studies on a cluster (MPI)").
#
#   sbatch tools/slurm/study.sbatch resources/examples/pvtol.toml
#   sbatch --export=ALL,STUDY_ARGS="--solver ipopt --trials 400" tools/slurm/study.sbatch my.toml
#   RESUME=1 sbatch tools/slurm/study.sbatch   # continue the project's latest study after a failure
#
# One rank per core: a rank is one evaluator (Ipopt solves in one thread, so the fast solver's
# threads are not used under MPI). The first task is the coordinator; it mostly waits.
#SBATCH --job-name=mpctuner-study
#SBATCH --ntasks=65
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=mpctuner-%j.log

set -euo pipefail
PROBLEM=${1:-resources/examples/pvtol.toml}
MPCTUNER=${MPCTUNER:-$(command -v mpctuner || echo build/app/mpctuner)}

# The project file lives on a disk local to rank 0's node, never on NFS or Lustre: SQLite's
# locking is not safe there. Rank 0 is the first task of the first node, where this script runs.
# Copy it to shared storage when the job ends (also after a failure, so that `resume` can start
# from it).
LOCAL=${LOCAL_PROJECT_DIR:-${SLURM_TMPDIR:-/tmp}/mpctuner-$SLURM_JOB_ID}
PROJECT=$LOCAL/study.mpcproj
KEEP=${KEEP_DIR:-$SLURM_SUBMIT_DIR}/study-$SLURM_JOB_ID.mpcproj
mkdir -p "$LOCAL"
# A project file is the .mpcproj and, until it is closed cleanly, its -wal file: copy both.
copy_project() {
  for suffix in "" -wal; do
    if [ -e "$1$suffix" ]; then cp "$1$suffix" "$2$suffix"; fi
  done
}
if [ -n "${RESUME:-}" ]; then
  copy_project "${RESUME_FROM:-$SLURM_SUBMIT_DIR/study.mpcproj}" "$PROJECT"
fi
save() { copy_project "$PROJECT" "$KEEP" && echo "project saved to $KEEP"; }
trap save EXIT

# --kill-on-bad-exit: a rank that dies ends the job at once (no rank waits for it); everything
# finished is already in the project file.
if [ -n "${RESUME:-}" ]; then
  srun --kill-on-bad-exit=1 --mpi=pmix "$MPCTUNER" resume "$PROJECT" --json "$LOCAL/study.json"
else
  srun --kill-on-bad-exit=1 --mpi=pmix "$MPCTUNER" study "$PROBLEM" ${STUDY_ARGS:-} --project "$PROJECT" \
    --json "$LOCAL/study.json"
fi
cp "$LOCAL/study.json" "${KEEP%.mpcproj}.json"
