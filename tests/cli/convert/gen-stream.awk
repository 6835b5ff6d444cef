# gen-stream.awk - a stream of N records (-v n=N) in seat-convert's own form
# (numbers in their shortest round-trip spelling, headers just before the
# first record of their kind), 25 records a case: case, 9 segment, 9 force,
# 6 ellipse; a `##` comment every 40 cases and an error record with a
# quoted message every 100.
function dec(a, b) { return b ? a "." b : a }
BEGIN {
    print "## gen-stream.awk " n
    hc = "#case,id,posture,recline_deg,stature_m,mass_kg,tilt,friction,seat"
    hs = "#segment,case,seg,name,mass_kg,length_m,x0_m,z0_m,x1_m,z1_m,joint_deg,com_m,contact"
    hf = "#force,case,seg,contact,delta_deg,fn_N,ft_N,ff_N,fd_N"
    he = "#ellipse,case,seg,side,u_m,v_m,theta_deg,F_N,A_per_m,B_per_m,k,a_m,b_m,p0_Pa"
    hx = "#error,case,stage,message"
    split("feet calf thigh pelvis lumbar thoracic2 thoracic1 cervical head", nm, " ")
    r = 0
    for (c = 0; r < n; c++) {
        id = sprintf("c%06d", c)
        if (c % 40 == 39) print "## comment after case " c ", with a comma"
        if (c == 0) print hc
        print "case," id ",normal," dec(90 + c % 90, c % 10) ",1.75,85,0.5,0.3,eco"; r++
        for (s = 1; s <= 9 && r < n; s++) {
            if (c == 0 && s == 1) print hs
            print "segment," id "," s "," nm[s] "," dec(s, (c + s) % 10) ",0.25," \
                dec(0, s) ",-" dec(0, (c * s) % 10) "," sprintf("1e-%02d", s + 4) "," dec(c % 7, 5) "," \
                (c * s) % 360 "," dec(0, 1 + s % 9) "," (s > 3); r++
        }
        for (s = 1; s <= 9 && r < n; s++) {
            if (c == 0 && s == 1) print hf
            print "force," id "," s "," (s > 3) ",-" dec(s, c % 10) "," dec(c % 500, s) \
                ",0,0.125," dec(1000 - s, 5); r++
        }
        for (s = 4; s <= 6 && r < n; s++)
            for (side = 0; side < 2 && r < n; side++) {
                if (c == 0 && s == 4 && side == 0) print he
                print "ellipse," id "," s "," (side ? "R" : "L") "," dec(0, 5 + side) "," \
                    dec(0, s) ",0," dec(100 + c % 50, side + 1) ",20,12.5,0.75,0.03,0.02," \
                    (3000 + c % 977); r++
            }
        if (c % 100 == 99 && r < n) {
            if (!seen_error) { print hx; seen_error = 1 }
            print "error," id ",contact,\"no root, case " c "\""; r++
        }
    }
}
