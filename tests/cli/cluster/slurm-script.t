# The Slurm array script of docs/cluster.md, copied from the page and run
# as its four array tasks would run it (the environment Slurm gives them,
# a small sweep): the parts merged equal the one-process run.
. "$CASE_DIR/lib.inc"
need seat-pipeline seat-convert h5dump
block '`sweep.sbatch`:' > sweep.sbatch
grep -q '^#SBATCH --array' sweep.sbatch || fail "no Slurm script found in docs/cluster.md"
SWEEP='--posture normal,erected --recline 90:180:10 --tilt 0.3,0.5'
export SWEEP
for id in 0 1 2 3; do
    SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=0 \
        SLURM_CPUS_PER_TASK=1 sh sweep.sbatch || fail "task $id exited $?"
done
[ "$(ls parts)" = "$(printf 'part-0.h5\npart-1.h5\npart-2.h5\npart-3.h5')" ] ||
    fail "parts: $(ls parts)"
same_as_whole parts/part-*.h5
