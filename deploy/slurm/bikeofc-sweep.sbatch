#!/usr/bin/env bash
# A bikeofc sweep on a Slurm allocation, as its owner (no root, no systemd):
#
#   sbatch -N 4 --exclusive deploy/slurm/bikeofc-sweep.sbatch SPEC [DB]
#   sbatch -N 1 -c 16 --time 2:00:00 deploy/slurm/bikeofc-sweep.sbatch SPEC [DB]
#
# The coordinator runs on the first node with DB (default bikeofc.db in the submit
# directory), one worker per node with the job's cores there, discovery over unicast to the
# allocation's nodes; the job ends once every experiment of SPEC is done. Stopped by
# scancel, preemption or --time, it stores what it holds: the same sbatch line continues
# the sweep, and so does `bikeofc resume ID --db DB`. More workers meanwhile:
# bikeofc-workers.sbatch. Settings and details: bikeofc-slurm (beside this file) and
# deploy/README.md, "Slurm".
#SBATCH --job-name=bikeofc-sweep
#SBATCH --ntasks-per-node=1
#SBATCH --open-mode=append
set -euo pipefail
# Slurm runs a copy of this script from its spool directory, but records where it was
# submitted from (the job's Command): bikeofc-slurm is beside that.
here=${BIKEOFC_DEPLOY_DIR:+$BIKEOFC_DEPLOY_DIR/slurm}
if [ -z "$here" ]; then
  command_path=$(scontrol show job -o "$SLURM_JOB_ID" | tr ' ' '\n' | sed -n 's/^Command=//p')
  here=$(dirname "$(readlink -f "$command_path")")
fi
exec "$here/bikeofc-slurm" sweep "$@"
