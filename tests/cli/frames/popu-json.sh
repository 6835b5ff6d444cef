# PoPu in-bed JSON: the ten Sensomatt snapshots (12 x 6, raw, the pitch
# given since the file has none); frame 1 as a map.
cd "$SEAT_DATASETS/recordings/popu_bed/preview_data/sensomatt_data/4" || exit 1
seat-frames --pitch 0.05 supine1_0.json | cut -d, -f1-16
seat-frames --pitch 0.05 --ascii --frames 1 supine1_0.json
seat-frames supine1_0.json
