# seat-fit on the Sensomative backrest recordings, where the participants
# leaned on command: the fitted lean (tilt, eq 32's share on the left)
# against the joystick's turn axis (field 30, > 0 = turn left).  Asserted:
# the fit runs on every frame (one `fit` record per data line, each
# loaded, each tilt in [0, 1]), and r is computed and positive.  r > 0 is a
# regression check, not independent evidence: the layout's lateral
# orientation (the mat turned 90 degrees, datasets/sensors/
# sensomative-backrest.csv `##` lines) was chosen on these two files, from
# their left share.  The r values are printed (docs/compare.md quotes them).
W="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files"
L="$TOP/datasets/sensors/sensomative-backrest.csv"
[ -r "$W/user1_s1.csv" ] || { echo "no $W"; exit 1; }
for u in user1_s1 user3_s1; do
    seat-fit --sensor "$W/$u.csv" --layout "$L" --label-field 30 > fit.csv ||
        { echo "$u: seat-fit failed"; exit 1; }
    lines=$(tr -d '\r' < "$W/$u.csv" | awk -F, 'NF == 32' | wc -l)
    awk -F, -v u=$u -v lines=$lines '
        /^#fit/ {for (i = 2; i <= NF; i++) c[$i] = i; next}
        $1 == "fit" {n++; if ($c["loaded"] != 1) bad++
                     x = $c["tilt"]; y = $c["label"]
                     if (!(x >= 0 && x <= 1)) bad++
                     sx+=x; sy+=y; sxx+=x*x; syy+=y*y; sxy+=x*y; e+=$c["edge"]}
        END {r = (n*sxy-sx*sy)/sqrt((n*sxx-sx*sx)*(n*syy-sy*sy))
             printf "%s: %d fit records for %d data lines, %d at a range edge, r(tilt, joystick turn) = %.3f\n", u, n, lines, e, r
             if (n != lines || bad) exit 1
             if (!(r > 0)) exit 1}' fit.csv || exit 1
done
