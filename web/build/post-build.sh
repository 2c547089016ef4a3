#!/usr/bin/env bash
# Trunk's post-build hook. Trunk runs the hooks of one stage at the same time, so the order is
# kept here: first the wasm loses its name section, then the service worker is written from the
# final files (their hashes make its version).
set -euo pipefail
here="$(dirname "$0")"
python3 "$here/strip-wasm-names.py"
bash "$here/write-service-worker.sh"
