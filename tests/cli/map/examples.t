# The examples of README.md, each run and checked for the
# shape of its output.
set -e
# the paper's subject's map in a terminal: a summary line naming six
# ellipses (three contacts x two sides), the map, the axis and scale lines
seat-segment --recline 135 | seat-forces | seat-contact | seat-map --ascii > a.txt
head -n 1 a.txt | grep -q '^case c000001  normal 135 deg tilt 0.5: 6 ellipses, sum F'
grep -q '^       +-*+$' a.txt
grep -q "^scale (kPa, largest of 2x4 cells of 5x5 mm): ' ' 0" a.txt
[ "$(grep -c '|$' a.txt)" -eq 25 ]   # 100 rows of 5 mm, 4 a character
if command -v gnuplot >/dev/null; then
    seat-segment --recline 135 | seat-forces | seat-contact | seat-map --png map135.png
    seat-segment --posture normal,erected --recline 135 | seat-forces | seat-contact \
      | seat-map --png fig6.png --title "normal vs erected, 135 deg"
    seat-segment --recline 135 --tilt 0.3 | seat-forces | seat-contact \
      | seat-map --png fig8.png --roi 0.08:0.2,-0.1:0.1
    for f in map135.png fig6.png fig8.png; do
        [ "$(od -An -tx1 -N4 $f | tr -d ' \n')" = 89504e47 ]
    done
fi
if command -v h5dump >/dev/null; then
    seat-segment --recline 90:180:5 | seat-forces | seat-contact \
      | seat-map --du-m 0.001 --dv-m 0.001 -o maps.h5
    h5dump -H -d /maps/pressure maps.h5 | grep -q '( 19, 500, 440 )'
fi
