# --dump draws one screen of a case as text: the case's values in the
# panel, the region of interest outlined at its heights, and a map that
# follows the recline.
cols=100
seat-tui --dump --roi 0.08:0.2 --recline 120 > s120 || { echo "dump failed"; exit 1; }
seat-tui --dump --roi 0.08:0.2 --recline 150 > s150 || exit 1
seat-tui --dump --roi 0.08:0.2 --recline 150 --size 120x30 > s150w || exit 1
[ "$(wc -l < s120)" = 40 ] || { echo "not 40 rows"; exit 1; }
[ "$(awk '{ if (length($0) > m) m = length($0) } END { print m }' s120)" -le $cols ] ||
    { echo "wider than $cols"; exit 1; }
[ "$(wc -l < s150w)" = 30 ] || { echo "--size 120x30 not 30 rows"; exit 1; }
grep -q 'recline   120\.0 deg' s120 || { echo "no recline 120"; exit 1; }
grep -q 'recline   150\.0 deg' s150 || { echo "no recline 150"; exit 1; }
grep -q 'posture   normal' s120 || { echo "no posture"; exit 1; }
grep -q 'body      paper' s120 || { echo "not the paper's subject"; exit 1; }
grep -q 'tilt      0\.50  friction 0\.30' s120 || { echo "no tilt/friction"; exit 1; }
grep -Eq 'peak +[0-9]+\.[0-9]+' s120 || { echo "no peak pressure"; exit 1; }
grep -Eq 'area cm2 +[0-9]+' s120 || { echo "no contact area"; exit 1; }
# the map (left of the panel) changes with the recline (eq 13: the normal
# forces depend on it)
cut -c1-68 s120 | sed -n '3,36p' > m120
cut -c1-68 s150 | sed -n '3,36p' > m150
cmp -s m120 m150 && { echo "the map is the same at 120 and 150 deg"; exit 1; }

# the box of the region of interest: between the map's top and bottom
# frame lines, two more +---+ lines; a row belongs to the region when its
# centre height (the label at its left, 2 decimals) lies in 0.08-0.20 m
awk 'NR >= 3 && NR <= 37 {
        if (substr($0, 6, 2) == "+-") edge[++n] = NR
        if (substr($0, 2, 4) ~ /^[0-9]\.[0-9][0-9]$/) v[NR] = substr($0, 2, 4) + 0
    }
    END {
        if (n != 4) { print n " frame/outline lines, want 4"; exit 1 }
        inside = 0
        for (r = edge[1] + 1; r < edge[4]; r++) {
            if (!(r in v)) continue
            if (r > edge[2] && r < edge[3]) {
                inside++
                if (v[r] < 0.075 || v[r] > 0.205) { print "row at " v[r] " m is inside the box"; exit 1 }
            } else if (v[r] > 0.085 && v[r] < 0.195) { print "row at " v[r] " m is outside the box"; exit 1 }
        }
        if (inside == 0) { print "no labelled row inside the box"; exit 1 }
    }' s120 || exit 1
seat-tui --dump --roi 0.2:0.35 | grep -q 'roi 0\.20-0\.35 m' || { echo "--roi not shown"; exit 1; }

# with a lateral range the box has sides: the columns of its corners (the
# first +--...--+ inside the frame; '+' and '-' are also shades) lie
# outside u -0.10..0.05 m and the next ones in, u of a column being its
# centre across the seat's width (datasets/seats/economy.csv)
W=$(awk -F, '$1 == "width_m" { print $2 }' "$SEAT_DATASETS/seats/economy.csv")
seat-tui --dump --roi 0.2:0.35,-0.1:0.05 > su || exit 1
grep -q 'roi v 0\.20-0\.35, u -0\.10-0\.05 m' su || { echo "lateral roi not shown"; exit 1; }
awk -v W="$W" -v u0=-0.1 -v u1=0.05 '
    NR == 3 { a = index($0, "+"); b = a + index(substr($0, a + 1), "+"); nu = b - a - 1 }
    NR > 3 && NR < 36 && !L {
        inner = substr($0, a + 1, nu)
        if (match(inner, /\+-----*\+/)) { L = RSTART; R = RSTART + RLENGTH - 1 }
    }
    function u(c) { return -W / 2 + (c - 0.5) * W / nu }
    END {
        if (!L || R <= L) { print "no box corners"; exit 1 }
        if (u(L) >= u0 && u(L) < u1) { print "left side at u " u(L) " is inside"; exit 1 }
        if (u(R) >= u0 && u(R) < u1) { print "right side at u " u(R) " is inside"; exit 1 }
        if (!(u(L + 1) >= u0 && u(L + 1) < u1)) { print "column at " u(L + 1) " is outside"; exit 1 }
        if (!(u(R - 1) >= u0 && u(R - 1) < u1)) { print "column at " u(R - 1) " is outside"; exit 1 }
    }' su || exit 1
exit 0
