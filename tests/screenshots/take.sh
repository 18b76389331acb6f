#!/usr/bin/env bash
# Saves PNGs of the main screens under Xvfb: tests/screenshots/take.sh [OUTPUT_DIR] (default build/screenshots).
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${1:-$top/build/screenshots}"
cmake --build "$top/build" --target screenshot_tour screenshot_wizard screenshot_campaign screenshot_asd screenshot_tracker >/dev/null
xvfb-run -a -s '-screen 0 1600x1000x24' "$top/build/tests/screenshots/screenshot_tour" "$out"
xvfb-run -a -s '-screen 0 1600x1000x24' "$top/build/tests/screenshots/screenshot_wizard" "$out"
xvfb-run -a -s '-screen 0 1600x1000x24' "$top/build/tests/screenshots/screenshot_campaign" "$out"
xvfb-run -a -s '-screen 0 1600x1000x24' "$top/build/tests/screenshots/screenshot_asd" "$out"
exec xvfb-run -a -s '-screen 0 1600x1000x24' "$top/build/tests/screenshots/screenshot_tracker" "$out"
