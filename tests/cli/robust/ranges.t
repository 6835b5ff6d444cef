# Issue 18 item 9 and 11: every stage checks the physical range of the
# numbers it reads (formats/schema.c's range table, sensor cells in
# formats/sensor_source.c), so nothing non-finite is computed or written;
# numbers in records are plain decimals.  Each refusal: exit 65, FILE:LINE
# and the column, no output file.
. "$CASE_DIR/lib.inc"
# refused KIND COL VALUE IN PROG OUT [TAIL]: with column COL of IN's first
# KIND record set to VALUE (its line in $n), PROG -i bad.csv -o OUT exits
# 65 with "PROG: bad.csv:$n: column 'COL'" and then TAIL (a regex), no OUT.
refused() {
    n=$(setcol "$1" "$2" "$3" "$4" bad.csv)
    expect 65 "^$5: bad.csv:$n: column '$2'${7:-}" "$6" "$5" -i bad.csv -o "$6"
}
seat-segment --recline 120,150 > s.csv && seat-forces -i s.csv > f.csv &&
    seat-contact -i f.csv > c.csv || exit 1
# the reproducers of the issue
refused ellipse p0_Pa 1e100 c.csv seat-map o.h5 ': 1e100 is outside \[0, 1e\+09\]'
expect 65 "^seat-map: bad.csv:$n: column 'p0_Pa'" - seat-map --ascii -i bad.csv
grep -q 'nan\|inf' out.txt && { echo "FAIL: seat-map printed nan/inf"; fails=$((fails + 1)); }
expect 65 "^seat-pipeline: bad.csv:$n: column 'p0_Pa'" o.h5 \
    seat-pipeline ingest -i bad.csv -o o.h5
refused segment mass_kg 1e300 s.csv seat-forces o.csv ': 1e300 is outside \[0, 300\]'
printf '1,2\n3,1e160\n' > mx.csv
expect 65 '^seat-frames: mx.csv:1: frame 1, pad 1, row 2, column 2: cell 1e\+160 is outside' \
    - seat-frames --pitch 0.01 mx.csv
expect 65 '^seat-compare: mx.csv:1: frame 1, pad 1, row 2, column 2: cell 1e\+160' \
    - seat-compare --pitch 0.01 --sensor mx.csv -i c.csv
printf '1,2\n3,0x10\n' > mx.csv
expect 65 "^seat-frames: mx.csv:2: frame 1 row 2 column 2: '0x10' is not a number" \
    - seat-frames --pitch 0.01 mx.csv
# negative or zero semi-axes, negative pressure and force
for col in a_m b_m; do
    for v in -0.01 0; do
        refused ellipse $col $v c.csv seat-map o.h5 ": $v is outside \(0, 10\]"
    done
done
refused ellipse p0_Pa -5 c.csv seat-map o.h5 ': -5 is outside'
refused ellipse F_N -1 c.csv seat-map o.h5 ': -1 is outside'
# segment lengths, angles; force values into seat-contact
refused segment length_m 1e6 s.csv seat-forces o.csv
refused segment joint_deg 1e5 s.csv seat-forces o.csv
refused force fn_N 1e30 f.csv seat-contact o.csv ': 1e30 is outside'
refused ellipse Es_Pa 1e20 c.csv seat-map o.h5
# a seat whose coefficients throw the surface beyond the scene
{ sed '/^c_/d' "$SEAT_DATASETS/seats/economy.csv"; echo 'c_0_1,1e300'; } > wild.csv
expect 65 "^seat-contact: \./wild.csv: the surface's depth w is" o.csv \
    seat-contact --seat ./wild.csv -i f.csv -o o.csv
# stress-strain data and moduli: within 1 GPa and 1 TPa
awk 'BEGIN { print "strain,stress_Pa"; for (i = 0; i <= 20; i++) printf "%.2f,%g\n", 0.02 * i, i == 7 ? 1e300 : 1e4 * i }' > ss.csv
expect 65 "^seat-material: ss.csv:9: column 'stress_Pa': 1e\+300 is above 1 GPa" \
    o.csv seat-material --data ss.csv -o o.csv
printf 'name,poisson,p_min_Pa,p_max_Pa,degree,c0,c1\nhard,0,0,1000,1,1e300,0\n' > hard.csv
expect 65 "^seat-contact: hard.csv:2: material 'hard': E\(P\) is 1e\+300 Pa" \
    o.csv seat-contact --seat-material hard.csv -i f.csv -o o.csv
# numbers are plain decimals: what strtod takes beyond them is refused
for v in 0x10 inf nan 1e infinity 0x1p3 -inf 1e- --1 1.2.3 . 1,5 '"1 "'; do
    n=$(setcol segment mass_kg "$v" s.csv bad.csv)
    t=$(printf '%s' "$v" | sed 's/^"//; s/"$//; s/,.*//')
    expect 65 "^seat-forces: bad.csv:$n: (column 'mass_kg': '$t' is not a (finite )?number|record of kind 'segment' has)" \
        o.csv seat-forces -i bad.csv -o o.csv
done
# a quoted blank is part of the field and refused; blanks around an
# unquoted field are CSV padding, which libcsv strips (the number reads)
refused segment mass_kg '" 5"' s.csv seat-forces o.csv ": ' 5' is not a number"
refused segment seg 0x7 s.csv seat-forces o.csv ": '0x7' is not an integer"
# the forms a decimal may take all read
for v in 12 12. .5e1 +1.2E+1 0012 ' 5' '5 '; do
    setcol segment mass_kg "$v" s.csv ok.csv >/dev/null
    seat-forces -i ok.csv > /dev/null || { echo "FAIL: '$v' refused"; fails=$((fails + 1)); }
done
# and in a data table (--surface-points)
printf 'u_m,v_m,w_m\n0,0,0\n0.1,0,0\n0,0.1,0\n0.1,0.1,0x1\n0.2,0.2,0\n' > pts.csv
expect 65 "^seat-contact: pts.csv:5: column 'w_m': '0x1' is not a number" o.csv \
    seat-contact --surface-points pts.csv -i f.csv -o o.csv
# a required column missing from the header is named (theta_deg included:
# without it the map would silently lose the ellipses' rotation)
for col in theta_deg a_m p0_Pa; do
    dropcol ellipse $col c.csv bad.csv
    expect 65 "^seat-map: bad.csv:[0-9]+: $col: required column is missing" \
        o.h5 seat-map -i bad.csv -o o.h5
done
# the optional ellipse columns (Es_Pa, Eh_Pa, moduli_clamped) may be left out
for col in Es_Pa Eh_Pa moduli_clamped; do dropcol ellipse $col c.csv c2.csv; mv c2.csv c.csv; done
seat-map -i c.csv -o ok.h5 || { echo "FAIL: optional columns required"; fails=$((fails + 1)); }
finish
