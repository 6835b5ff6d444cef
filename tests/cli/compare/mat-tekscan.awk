# mat-tekscan.awk - writes a small Tekscan ASCII export: 24 x 16 sensels at
# 2 cm, raw counts (integers, exact in an archive's float32), frames 1-3 a
# round spot that grows with the frame number; sensel (1,1) missing (B).
# Used by archive-sensor.t here and by tests/cli/tui/archive-input.t.
BEGIN {
    rows = 24; cols = 16
    print "DATA_TYPE MOVIE"; print "ROWS " rows; print "COLS " cols
    print "ROW_SPACING 2 cm"; print "COL_SPACING 2 cm"
    print "START_FRAME 1"; print "END_FRAME 3"; print "UNITS RAW"
    print "ASCII_DATA @@"; print ""
    for (f = 1; f <= 3; f++) {
        print "Frame " f
        for (r = 0; r < rows; r++) {
            line = ""
            for (c = 0; c < cols; c++) {
                d2 = (r - 12) ^ 2 + (c - 7.5) ^ 2
                v = f * 40 - d2; v = v > 0 ? int(v) : 0
                line = line (c ? "," : "") (r == 0 && c == 0 ? "B" : v)
            }
            print line
        }
        print ""
    }
    print "@@"
}
