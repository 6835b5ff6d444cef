# A malformed --roi is a usage error with nothing on stdout.
cp "$TOP/tests/cli/map/ellipses.csv" .
seat-map --roi 0.08:0.2,0.1:0.0 -i ellipses.csv
