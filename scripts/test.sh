#!/usr/bin/env bash
# Installs what is missing, builds rotlab (Release) and runs the whole test suite with CTest,
# GUI tests included (they start their own Xvfb through xvfb-run). Ends with CTest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset default
cmake --build --preset default -j "$(nproc)"
ctest --preset default -j "$(nproc)"
