# XSENSOR: frame by frame and pad by pad (101 frames x 2 insoles), the
# figures seat-frames computes from the cells agree with those XSENSOR
# wrote: Average Pressure = mean of the loaded sensels (contact_mean), Peak
# Pressure = peak, Contact Area = loaded sensels x sensel area, Est. Load =
# pressure x area.  The file prints cells and figures to 0.01, so means and
# peaks agree to 0.01 mmHg; it prints the sensel width as 0.86 cm (to
# 0.005/0.86 = 0.6 %), so areas and loads agree to 1.2 %.
f="$SEAT_DATASETS/recordings/pressuRe_exports/inst/extdata/xsensor_data.csv"
[ -r "$f" ] || { echo "no $f"; exit 1; }
seat-frames "$f" > frames.csv || exit 1
awk -F, 'function abs(x) {return x < 0 ? -x : x}
         /^#frame/{for(i=2;i<=NF;i++)c[$i]=i}
         /^frame,/{n++
           if (abs($c["contact_mean"] - $c["vendor_mean"]) > 0.0101) {bad++; print "mean", $c["frame"], $c["pad"]}
           if ($c["peak"] != $c["vendor_peak"]) {bad++; print "peak", $c["frame"], $c["pad"]}
           if ($c["units"] != "mmHg") {bad++; print "units", $c["units"]}
           if ($c["vendor_contact_m2"] > 0) {
             if (abs($c["contact_m2"] / $c["vendor_contact_m2"] - 1) > 0.0117) {bad++; print "area", $c["frame"], $c["pad"]}
             if ($c["vendor_load_N"] > 1 && abs($c["load_N"] / $c["vendor_load_N"] - 1) > 0.0127) {bad++; print "load", $c["frame"], $c["pad"]}
           } else if ($c["contact_m2"] != 0) {bad++; print "area not 0", $c["frame"]}
         }
         END{if (n != 202) {print n " records, not 202"; exit 1} exit bad > 0}' frames.csv
