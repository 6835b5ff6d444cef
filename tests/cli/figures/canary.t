# No string from data, options or the environment makes gnuplot run a
# command: hostile case ids, postures, --title, --png names, TMPDIR,
# seat-material's data file name and curve column (backquotes, system(),
# quotes of both kinds, a lone quote, @macros, a trailing backslash, a
# newline).  Each run draws a complete figure under the exact name given or
# refuses with a message; the canary the injected command would create
# never appears (it is named by an absolute path, and by $SEAT_CANARY for
# a shell).
. "$CASE_DIR/lib.inc"
SEAT_CANARY=$PWD/CANARY
export SEAT_CANARY
nl='
'
i=0
for s in "\`touch $SEAT_CANARY\`" "system(\"touch $SEAT_CANARY\")" \
         "' . system('touch $SEAT_CANARY') . '" "''' . system(\"touch $SEAT_CANARY\") . '''" \
         "a\"b\`touch $SEAT_CANARY\`\"c" "@x \`touch \$SEAT_CANARY\`" "trailing\\" \
         "line1${nl}set output '/tmp/x'${nl}\`touch $SEAT_CANARY\`" "o'neil" "'"; do
    i=$((i + 1))
    # one run with all four at once: a case id and a posture from the
    # stream, --title, the --png name, TMPDIR (a slash in the string would
    # make the names other folders: a plain name stands in then)
    hostile_stream "id$s" "normal$s" > s$i.csv
    case "$s" in */*) n="name$i.png" t="tmp$i" ;; *) n="n$s.png" t="tmp$s" ;; esac
    mkdir -- "$t" || fail "mkdir $t"
    TMPDIR=$PWD/$t seat-map --png "$n" --title "T$s" -i s$i.csv 2>err ||
        fail "seat-map, string $i: $(cat err)"
    png_ok "$n" || fail "seat-map, string $i: not a complete PNG"
    [ -z "$(ls -A -- "$t")" ] || fail "left in TMPDIR $i: $(ls -A -- "$t")"
    # seat-material: the data file's name and its curve column
    case "$s" in */*) m="mat$i.csv" ;; *) m="m$s.csv" ;; esac
    awk -v c="$s" -F, 'BEGIN { OFS = ","; q = "\""; gsub(q, q q, c); c = q "c" c q }
        $3 == "b" { $3 = c } { print }' "$SEAT_DATASETS/materials/foam-example-data.csv" > "$m"
    seat-material --data "$m" --png "$m.png" > /dev/null 2>err ||
        fail "seat-material $i: $(cat err)"
    png_ok "$m.png" || fail "seat-material $i: not a complete PNG"
    [ -e "$SEAT_CANARY" ] && fail "string $i ran a command: $s"
done
# a newline in the --png name (once a 0-byte PNG): that very name
seat-map --png "new${nl}line.png" -i "$TOP/tests/cli/map/ellipses.csv" 2>err ||
    fail "newline name: $(cat err)"
png_ok "new${nl}line.png" || fail "newline name: not a complete PNG"
seat-material --data "m'.csv" --png "mat${nl}\`touch \$SEAT_CANARY\`.png" > /dev/null 2>err ||
    fail "seat-material newline name: $(cat err)"
png_ok "mat${nl}\`touch \$SEAT_CANARY\`.png" || fail "seat-material newline name"
# the exact names asked for, and nothing else (no temporaries)
[ -f "no'neil.png" ] && [ -f "n'.png" ] && [ -f "ntrailing\\.png" ] &&
    [ -f "n@x \`touch \$SEAT_CANARY\`.png" ] ||
    fail "names changed: $(ls)"
no_temporaries . 
[ -e "$SEAT_CANARY" ] && fail "canary"
# the paper job: a hostile --figures folder
seat-pipeline paper --sensor-root /nonexistent -o p.h5 \
    --figures "figs\`touch $SEAT_CANARY\`'" > /dev/null 2>err || fail "paper: $(cat err)"
for f in fig6 fig7 fig8 fig-recline-sweep; do
    png_ok "figs\`touch $SEAT_CANARY\`'/$f.png" || fail "paper: $f.png"
done
[ -e "$SEAT_CANARY" ] && fail "paper ran a command"
no_temporaries "figs\`touch $SEAT_CANARY\`'" "figs\`touch $SEAT_CANARY\`'/data"
# one colour map: every figure's script sets viridis (matplotlib's ends,
# #440154 and #fde725, as in the TUI) with zero white, and no other palette
for f in "figs\`touch $SEAT_CANARY\`'"/data/*.gp; do
    grep -q "^set palette defined (0 '#ffffff', 1e-06 '#440154', .* 1 '#fde725')$" "$f" ||
        fail "$f: not the viridis palette"
    [ "$(grep -c "^set palette" "$f")" = 1 ] || fail "$f: another palette"
done
exit 0
