# The examples of README.md that run without a terminal.
d="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files/user1_s1.csv"
seat-tui --dump --recline 150 --size 80x24 > a || { echo "example 3 failed"; exit 1; }
[ "$(wc -l < a)" = 24 ] || { echo "not 24 rows"; exit 1; }
grep -q 'recline   150\.0 deg' a || { echo "no recline 150"; exit 1; }
# at 80x24 the whole scale is there: shades in threes, the top at the end
grep -Eq 'kPa \.:-[0-9.]+ =\+\*[0-9.]+ #%@[0-9.]+$' a || { echo "scale incomplete"; cat a; exit 1; }
seat-tui --dump --size 120x32 --sensor "$d" --frame 500 > b || { echo "example 4 failed"; exit 1; }
[ "$(wc -l < b)" = 32 ] || { echo "not 32 rows"; exit 1; }
grep -q 'sensor frame 500 (500/3089)' b || { echo "not frame 500"; exit 1; }
exit 0
