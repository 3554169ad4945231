#!/usr/bin/env bash
# The HTML viewer in a real browser: writes a viewer page with a proof, opens it from disk in
# headless Chromium (software WebGL), and checks that it rendered: the page's "ready" message,
# no error in the console, and a screenshot that is not blank.
#   check_viewer.sh OMPL_INFEAS SCENE PROOF WORKDIR
# Exit 4 (skipped) when Chromium is not installed.
set -euo pipefail
tool=$1 scene=$2 proof=$3 work=$4
command -v chromium >/dev/null 2>&1 || { echo "chromium not installed: skipped"; exit 4; }
mkdir -p "$work"
page=$work/viewer.html shot=$work/viewer.png log=$work/viewer-console.log
rm -f "$page" "$shot" "$log"
"$tool" render "$scene" --proof "$proof" --out "$page"
# Its own profile directory: no state from, or left for, another run.
timeout 120 chromium --headless --no-sandbox --user-data-dir="$work/chromium-profile" \
  --use-angle=swiftshader --enable-unsafe-swiftshader --enable-logging=stderr --v=0 \
  --window-size=900,650 --virtual-time-budget=5000 --screenshot="$shot" "file://$page" 2>"$log" >/dev/null || {
  cat "$log" >&2
  echo "chromium failed" >&2
  exit 1
}
grep -a 'CONSOLE' "$log" || true
if grep -aE 'CONSOLE.*(ompl_infeas viewer error|Uncaught)' "$log"; then
  echo "the viewer reported errors (above)" >&2
  exit 1
fi
grep -aqE 'CONSOLE.*ompl_infeas viewer ready: [0-9]+ frames' "$log" || {
  echo "the viewer never said it was ready" >&2
  exit 1
}
/usr/bin/python3 - "$shot" <<'PY'
import sys
import matplotlib.image as image
pixels = image.imread(sys.argv[1])[..., :3]
rows, cols = pixels.shape[:2]
body = pixels[60:, :]  # below the control bar
background = body[5, 5]
differs = (abs(body - background).sum(axis=2) > 0.05).mean()
colours = len({tuple((p * 16).astype(int)) for p in body.reshape(-1, 3)[::37]})
print(f"screenshot {cols}x{rows}: {differs:.1%} of the view differs from the background, {colours} colours")
if differs < 0.01 or colours < 8:
    sys.exit("the screenshot is blank")
PY
