#!/usr/bin/env bash
# Installs what is missing, builds rotlab (Release) and starts the explorer.
# Without a display (no $DISPLAY) it instead prints the lecture's exercise in all 24 Euler
# conventions and renders the explorer's panes to rotlab-screenshot.png under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset default
cmake --build --preset default -j "$(nproc)"
if [ -n "${DISPLAY:-}" ]; then
  exec build/bin/rotlab-gui "$@"
fi
echo "No display: the lecture's exercise, 80 deg about (1,1,1)/sqrt(3), in all 24 conventions:"
build/bin/rotlab convert --axis-angle 1,1,1,80 --to euler:all
xvfb-run -a -s "-screen 0 1920x1080x24" build/bin/rotlab render --pane all \
  --rotation "axis-angle 1,1,1 80" --size 1600x1000 --out rotlab-screenshot.png
echo "Rendered the explorer to $(pwd)/rotlab-screenshot.png (run 'xvfb-run -a build/bin/rotlab-gui' for the live window)."
