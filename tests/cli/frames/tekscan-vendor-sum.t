# Tekscan I-Scan: for every one of the 309 frames of the real export, the
# sum of the cells seat-frames read equals the "Raw Sum" Tekscan wrote on
# the frame's own line (column vendor_sum): an independent check of the
# reader, frame by frame.
f="$SEAT_DATASETS/recordings/pressuRe_exports/inst/extdata/iscan_test.csv"
[ -r "$f" ] || { echo "no $f"; exit 1; }
seat-frames "$f" > frames.csv || exit 1
awk -F, '/^#frame/{for(i=2;i<=NF;i++)c[$i]=i}
         /^frame,/{n++; if ($c["sum"] != $c["vendor_sum"]) {bad++; print "frame " $c["frame"] ": sum " $c["sum"] " vendor " $c["vendor_sum"]}}
         END{if (n != 309) {print n " frames, not 309"; exit 1} exit bad > 0}' frames.csv
