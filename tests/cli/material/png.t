# --png draws the figure with gnuplot: a PNG file (its 8-byte signature),
# no temporary files left beside it, and the materials file as without it.
command -v gnuplot >/dev/null || { echo "no gnuplot"; exit 77; }
cp "$SEAT_DATASETS/materials/foam-example-data.csv" foam.csv
seat-material --data foam.csv --name f --png fig.png > with.csv || exit 1
seat-material --data foam.csv --name f > without.csv || exit 1
[ "$(od -An -tx1 -N8 fig.png | tr -d ' \n')" = 89504e470d0a1a0a ] || { echo "not a PNG"; exit 1; }
[ "$(ls | sort | tr '\n' ' ')" = "fig.png foam.csv with.csv without.csv " ] || { echo "left: $(ls)"; exit 1; }
diff with.csv without.csv | grep '^[<>]' | grep -v '^[<>] ## seat-material ' && exit 1
# a figure that cannot be written is an output error, and no file is made
seat-material --data foam.csv --png no-such-dir/fig.png > x.csv 2> err
[ $? = 73 ] || { cat err; exit 1; }
grep -q 'cannot create.*no-such-dir/fig.png' err || { cat err; exit 1; }
exit 0
