# The GNU parallel recipe of docs/cluster.md, copied from the page and run
# here with 4 parts of a small sweep: the merged archive (copied and
# virtual) equals the one-process run.
. "$CASE_DIR/lib.inc"
need seat-pipeline seat-convert h5dump parallel
recipe=$(block 'parallel-recipe.t runs the block below')
[ -n "$recipe" ] || fail "no recipe found in docs/cluster.md"
printf '%s\n' "$recipe" | grep -q 'parallel ' || fail "the block is not the parallel recipe"
SWEEP='--posture normal,erected --recline 90:180:10 --tilt 0.3,0.5'
N=4
eval "$recipe" || fail "the recipe exited $?"
[ -f sweep.h5 ] || fail "the recipe wrote no sweep.h5"
[ "$(ls parts | wc -l)" = 4 ] || fail "4 parts expected: $(ls parts)"
for k in 1 2 3 4; do
    h5dump -a /shard "parts/part-$k.h5" | grep -q "\"$k/4\"" || fail "part-$k.h5 is not shard $k/4"
done
same_as_whole parts/part-*.h5
records sweep.h5 > sweep.rec
cmp whole.h5.rec sweep.rec || fail "the recipe's sweep.h5 differs from the one-process run"
