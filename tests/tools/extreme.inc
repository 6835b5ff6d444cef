# extreme.inc - sourced by frames/extreme-values.t and compare/show-extreme.t
# (as . "$TOP/tests/tools/extreme.inc"): issue 18 item 4's extreme frames
# and the shades their maps must have.  The shades follow from the
# definition (compare_show.c): a cell's shade is
# ":-=+*#%@"[floor(7.999 * x / peak)], '.' for x <= 0.
# extreme_frames: write each frame and call the case's own
#   show FILE EXPECTED-ROWS...   (it reads $opts, sets fail=1 on a mismatch).
extreme_frames() {
    # 1, 2, 3 against a peak of 1e9 are all ':' and the peak is '@'
    printf '1,2\n3,1e9\n' > huge.csv
    show huge.csv '::' ':@'
    # (a negative reading is refused unless --allow-negative: negative.t)
    printf '1,2\n3,-1e9\n' > negative.csv
    opts=--allow-negative
    show negative.csv '=#' '@.'
    opts=
    printf '5,5\n5,5\n' > constant.csv
    show constant.csv '@@' '@@'
    printf '0,0\n0,0\n' > zero.csv
    show zero.csv '..' '..'
}
# refused_beyond COMMAND...: beyond a reader's physical range (|cell| <= 1e9
# in the file's units) a cell is refused with its place, never drawn or
# summed: COMMAND beyond.csv exits 65 naming the cell (else fail=1).
refused_beyond() {
    printf '1,2\n3,1e308\n' > beyond.csv
    "$@" beyond.csv >out 2>err; st=$?
    [ $st -eq 65 ] || { echo "beyond.csv: exit $st, want 65"; fail=1; }
    grep -q 'beyond.csv:.*cell 1e+308 is outside' err || { echo "beyond.csv: message"; cat err; fail=1; }
}
