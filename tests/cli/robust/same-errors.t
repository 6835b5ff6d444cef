# Every stage program refuses the same bad input the same way (issue 12):
# one table of bad inputs, run through all five stage programs, must give
# one stderr line of the form "PROG: FILE[:LINE]: [field: ]message" that
# is identical once the program's name is replaced, the same exit status,
# and no output file.  The expected FILE:LINE is found independently
# (grep -n on the bad file; in an archive, on its stream, seat-convert
# -i); the expected statuses are sysexits (66 no
# input, 65 bad data).
. "$CASE_DIR/lib.inc"
seat-segment --recline 120,150 | seat-forces | seat-contact > c.csv &&
    seat-convert -i c.csv -o c.h5 || exit 1
printf '1,2\n3,4\n' > mx.csv
# The programs, each with the output it writes (-o).
progs='seat-segment -o o.csv
seat-forces -o o.csv
seat-contact -o o.csv
seat-map -o o.h5
seat-compare --pitch 0.01 --sensor mx.csv -o o.csv'

# The bad inputs, each made from c.csv.
col=$(awk -F, '/^#segment/ { for (i = 1; i <= NF; i++) if ($i == "mass_kg") print i; exit }' c.csv)
awk -F, -v OFS=, -v c="$col" '/^segment,c000001,4,/ && !d { $c = "abc"; d = 1 } { print }' \
    c.csv > nan.csv
awk '{ print } /^segment,c000001,4,/ && !d { print; d = 1 }' c.csv > rep.csv
grep -v '^segment,c000001,4,' c.csv > inc.csv
head -c $(($(wc -c < c.csv) - 40)) c.csv > trunc.csv
head -c 3000 /dev/zero | tr '\0' x > bad.h5
head -c 2000 c.h5 > cut.h5
seat-convert -i rep.csv -o rep.h5 || exit 1 # seat-convert keeps it as it is
h5rep=$(seat-convert -i rep.h5 | grep -n '^segment,c000001,4,' | sed -n 2p | cut -d: -f1)
seg4=$(grep -n '^segment,c000001,4,' c.csv | head -n 1 | cut -d: -f1)
case1=$(grep -n '^case,c000001,' c.csv | cut -d: -f1)
last=$(wc -l < trunc.csv); last=$((last + 1)) # the unfinished last line
# input|status|stderr after "PROG: "
table="no-such.csv|66|no-such.csv: cannot open: No such file or directory
trunc.csv|65|trunc.csv:$last: record of kind 'balance' has [0-9]+ fields, its header [0-9]+
nan.csv|65|nan.csv:$seg4: column 'mass_kg': 'abc' is not a number
rep.csv|65|rep.csv:$((seg4 + 1)): column 'seg': a second segment record for seg 4
inc.csv|65|inc.csv:$case1: case has 8 of the 9 segment records
rep.h5|65|rep.h5:$h5rep: column 'seg': a second segment record for seg 4
bad.h5|65|bad.h5: named as an archive, but not an HDF5 file \\(no HDF5 signature\\)
cut.h5|65|cut.h5: not an HDF5 file, or a truncated one"

printf '%s\n' "$table" > table.txt
while IFS='|' read -r in want msg; do
    : > seen.txt
    printf '%s\n' "$progs" > progs.txt
    while read -r prog args; do
        out=o.csv; case $args in *o.h5*) out=o.h5 ;; esac
        # shellcheck disable=SC2086
        expect "$want" "^$prog: $msg\$" "$out" $prog $args -i "$in"
        grep -v ': warning: ' err.txt | sed "s/^$prog: /PROG: /" >> seen.txt
        [ "$(grep -vc ': warning: ' err.txt)" -eq 1 ] || {
            echo "FAIL: $prog -i $in: not one stderr line"; fails=$((fails + 1)); }
    done < progs.txt
    # the five lines, program names replaced, are one line
    [ "$(sort -u seen.txt | wc -l)" -eq 1 ] || {
        echo "FAIL: -i $in: the programs word it differently:"; sort -u seen.txt
        fails=$((fails + 1)); }
done < table.txt
finish
