# novel pliance: frame by frame (281 frames), the load seat-frames sums
# (pressure x cell area) and its centre of pressure agree with the force and
# centre the vendor wrote in the file's force section.  The file prints
# pressures to 0.001 kPa, forces to 0.001 N and centres to 0.001 cm, and
# its cells are 0.528 x 1.028 cm (0.542784 cm2, printed as 0.5428), so a
# frame with n loaded cells agrees to
#   load:   0.0005 N + n x 0.0005 kPa x 0.542784 cm2 x 0.1 N/(kPa cm2)
#           + 2e-4 x force (the printed cell area),
#   centre: 0.0005 cm + n x 0.0005 kPa x 0.542784 cm2 x 33.4 cm (the mat's
#           diagonal: the farthest a cell is from the centre)
#           / (10 x force, the sum of p x a in kPa cm2).
# The vendor measures its centre from the mat's opposite corner; seat-frames
# gives it turned into the frame's own coordinates (vendor_cop_u_m, _v_m).
f="$SEAT_DATASETS/recordings/pressuRe_exports/inst/extdata/pliance_test.asc"
[ -r "$f" ] || { echo "no $f"; exit 1; }
seat-frames "$f" > frames.csv || exit 1
seat-frames --format pliance "$f" > forced.csv || exit 1
tail -n +2 forced.csv > a; tail -n +2 frames.csv > b
cmp -s a b || { echo "--format pliance differs"; exit 1; }
awk -F, 'function abs(x) {return x < 0 ? -x : x}
         /^#frame/{for(i=2;i<=NF;i++)c[$i]=i}
         /^frame,/{n++
           F = $c["vendor_load_N"]; k = $c["contact_cells"]
           if ($c["units"] != "kPa" || $c["rows"] != 29 || $c["cols"] != 28 || $c["cells"] != 812) {bad++; print "grid", $0}
           if (F == "" || abs($c["load_N"] - F) > 0.0005 + k * 0.0005 * 0.0542784 + 2e-4 * F) {bad++; print "load", $c["frame"], $c["load_N"], F}
           tol = 0.0005e-2 + k * 0.0005 * 0.542784 * 0.334 / (10 * F)
           if (abs($c["cop_u_m"] - $c["vendor_cop_u_m"]) > tol || abs($c["cop_v_m"] - $c["vendor_cop_v_m"]) > tol) {bad++; print "cop", $c["frame"]}
           if (n == 1 && $c["time_s"] != 5.79167) {bad++; print "time", $c["time_s"]}
           last = $c["time_s"]}
         END{if (n != 281) {print n " records, not 281"; exit 1}
             if (last != 17.45833) {print "last time " last; exit 1}
             exit bad > 0}' frames.csv
