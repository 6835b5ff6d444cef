# In a Slurm job array --shard defaults from the task's environment:
# --array=1-4 (SLURM_ARRAY_TASK_MIN=1) and --array=0-3 give the same four
# parts, %a in -o is the task id, an explicit --shard wins, and hostile
# values are usage errors (64) that say which variable.
. "$CASE_DIR/lib.inc"
need seat-pipeline seat-convert
S='--recline 90:180:10'
for k in 1 2 3 4; do seat-pipeline $S --shard $k/4 -o want-$k.h5 || fail "shard $k"; done
for id in 1 2 3 4; do
    SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=1 \
        seat-pipeline $S -o 'one-%a.h5' || fail "task $id of 1-4"
done
for id in 0 1 2 3; do
    SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=0 \
        seat-pipeline $S -o "zero-$id.h5" || fail "task $id of 0-3"
done
# --array=0-6:2: tasks 0, 2, 4, 6
SLURM_ARRAY_TASK_ID=4 SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_STEP=2 \
    seat-pipeline $S -o step-4.h5 || fail "task 4 of 0-6:2"
for k in 1 2 3 4; do
    records want-$k.h5 > w; records one-$k.h5 > o; records zero-$((k - 1)).h5 > z
    cmp w o && cmp w z || fail "task $k is not shard $k/4"
done
records step-4.h5 | cmp - "$(records want-3.h5 > w3; echo w3)" || fail "step: task 4 is not shard 3/4"
h5dump -a /shard one-2.h5 | grep -q '"2/4"' || fail "no shard attribute"
# an explicit --shard wins
SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_COUNT=4 seat-pipeline $S --shard 1/4 -o x.h5 || fail "explicit"
records x.h5 | cmp - w3 >/dev/null && fail "--shard 1/4 gave part 3"
records x.h5 > x; records want-1.h5 | cmp - x || fail "--shard 1/4 not part 1"
# hostile environments
bad() { # bad PATTERN VAR=VALUE...: exit 64, message naming it, no archive
    pat=$1; shift
    env "$@" seat-pipeline $S -o bad.h5 2> err; st=$?
    [ $st = 64 ] || { cat err; fail "$*: exit $st, want 64"; }
    grep -q -- "$pat" err || { cat err; fail "$*: no '$pat'"; }
    [ ! -e bad.h5 ] || fail "$*: left bad.h5"
}
bad "SLURM_ARRAY_TASK_ID='x1' is not a whole number" SLURM_ARRAY_TASK_ID=x1 SLURM_ARRAY_TASK_COUNT=4
bad "SLURM_ARRAY_TASK_ID='-1' is not a whole number" SLURM_ARRAY_TASK_ID=-1 SLURM_ARRAY_TASK_COUNT=4
bad "SLURM_ARRAY_TASK_COUNT='0' is not a whole number >= 1" SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=0
bad "SLURM_ARRAY_TASK_COUNT='99999999999999999999999' is not" SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=99999999999999999999999
bad 'SLURM_ARRAY_TASK_ID=4 is not one of the 4 tasks' SLURM_ARRAY_TASK_ID=4 SLURM_ARRAY_TASK_COUNT=4
bad 'SLURM_ARRAY_TASK_ID=0 is not one of the 4 tasks' SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=1
bad 'SLURM_ARRAY_TASK_COUNT is not' SLURM_ARRAY_TASK_ID=1
bad "SLURM_ARRAY_TASK_MIN='1;id' is not" SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=4 'SLURM_ARRAY_TASK_MIN=1;id'
SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=4 seat-pipeline $S --via-pipes -o bad.h5 2> err
[ $? = 64 ] && grep -q 'via-pipes cannot run a shard' err || { cat err; fail "--via-pipes in an array task"; }
# --shard itself: K >= 1, K <= N, numbers only
for s in 0/4 5/4 -1/4 x/4 1/0 1/4x 99999999999999999999/99999999999999999999; do
    seat-pipeline $S --shard "$s" -o bad.h5 2>/dev/null; st=$?
    [ $st = 64 ] || fail "--shard $s: exit $st, want 64"
done
exit 0
