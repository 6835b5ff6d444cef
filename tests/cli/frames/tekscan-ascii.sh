# --ascii: frame 5 of the I-Scan export as a map: blank where a sensel is
# `B`, '.' at zero, the two loaded spots of the finger test.
cd "$SEAT_DATASETS/recordings/pressuRe_exports/inst/extdata" || exit 1
seat-frames --ascii --frames 5 iscan_test.csv
