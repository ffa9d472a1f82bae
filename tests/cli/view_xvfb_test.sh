#!/usr/bin/env bash
# The native window (`teardrop view`) on a virtual X display: GLFW opens a window with the API
# asked for, the scene renders for the frames asked for, and the statistics say what was drawn.
#   view_xvfb_test.sh TEARDROP_BINARY API OUT_DIR
set -euo pipefail
bin=$1 api=$2 out=$3
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v xvfb-run >/dev/null || fail "xvfb-run missing (apt-get install xvfb xauth; ./teardrop installs it)"
stats="$out/view_$api.json"
rm -f "$stats"
xvfb-run -a -s "-screen 0 640x480x24" \
  "$bin" view --api "$api" --scene primitives --size 320x180 --frames 8 --stats "$stats" \
  >"$out/view_$api.log" 2>&1 || fail "view exited non-zero: $(tail -20 "$out/view_$api.log")"
[ -s "$stats" ] || fail "no statistics written"
grep -q "\"frames\":8" "$stats" || fail "not 8 frames: $(head -c 300 "$stats")"
grep -q "\"api\":\"$api\"" "$stats" || fail "api is not $api: $(head -c 300 "$stats")"
grep -Eq '"triangles":[1-9]' "$stats" || fail "nothing drawn: $(head -c 400 "$stats")"
grep -q '"passes":\["forward"' "$stats" || fail "no forward pass: $(head -c 400 "$stats")"
echo "view on Xvfb ($api): ok"
