#!/usr/bin/env bash
# More workers for a sweep that runs already (bikeofc-sweep.sbatch of the same DB), as
# another job or a job array; each job's workers join the sweep's coordinator and leave
# when the sweep ends or the job's time does:
#
#   sbatch -N 2 --exclusive deploy/slurm/bikeofc-workers.sbatch [DB]
#   sbatch --array=1-8 -c 8 deploy/slurm/bikeofc-workers.sbatch [DB]
#   sbatch --dependency=after:SWEEP_JOB -N 8 --exclusive deploy/slurm/bikeofc-workers.sbatch
#
# DB (default bikeofc.db in the submit directory) names the sweep; submit from the same
# directory. Details: bikeofc-slurm (beside this file) and deploy/README.md, "Slurm".
#SBATCH --job-name=bikeofc-workers
#SBATCH --ntasks-per-node=1
#SBATCH --open-mode=append
set -euo pipefail
here=${BIKEOFC_DEPLOY_DIR:+$BIKEOFC_DEPLOY_DIR/slurm}
if [ -z "$here" ]; then
  command_path=$(scontrol show job -o "$SLURM_JOB_ID" | tr ' ' '\n' | sed -n 's/^Command=//p')
  here=$(dirname "$(readlink -f "$command_path")")
fi
exec "$here/bikeofc-slurm" workers "$@"
