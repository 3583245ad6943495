#!/bin/sh
# The app under Xvfb doing lasso -> span -> stroke with the auto tool (docs/methods3d.md, "The
# axis widget"). Stage 1 draws an arc and lassos its top; stage 2 reads the selected point and the
# camera from the saved session, spans the widget's y and z axes (the plane normal to x through
# the point) and draws a known curve in that plane. Writes s1.png, s2.png and truth.json in DIR.
set -e
DIR=${1:-/tmp/axis_widget_demo}
HERE=$(cd "$(dirname "$0")" && pwd)
SKEIN=${SKEIN:-$HERE/../../build/release/cli/skein}
mkdir -p "$DIR" && cd "$DIR"
rm -f doc.json doc.json.journal.jsonl
echo '{"skein_session": 1, "layers": [{"name": "base", "meshes": []}], "events": []}' > doc.json
python3 "$HERE/stage1_curve_and_lasso.py"
xvfb-run -a -s '-screen 0 1600x1000x24' "$SKEIN" doc.json --input-script s1.json --screenshot s1.png
"$SKEIN" replay doc.json --out model.json
python3 "$HERE/stage2_span_and_stroke.py"
xvfb-run -a -s '-screen 0 1600x1000x24' "$SKEIN" doc.json --input-script s2.json --screenshot s2.png
"$SKEIN" replay doc.json --out model2.json
