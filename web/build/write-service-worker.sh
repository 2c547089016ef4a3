#!/usr/bin/env bash
# The app build's last step (build_app.py): writes the list of the built files to precache and a
# content version (of every built file) into sw.js. Usage: write-service-worker.sh BUILT_APP_DIR
set -euo pipefail
cd "${1:?usage: write-service-worker.sh BUILT_APP_DIR}"
mapfile -t files < <(find . -type f ! -name sw.js -printf '%P\n' | LC_ALL=C sort)
version=$(sha256sum "${files[@]}" | sha256sum | cut -c1-16)
# The samples are cached when first opened, not on the first visit (they are 2 MB in all), and so
# is the WebGPU module (web_gpu*, 3.5 MB gzipped), which only a hardware adapter's visit fetches.
mapfile -t precached < <(printf '%s\n' "${files[@]}" | grep -v -e '^samples/' -e '^web_gpu')
list=$(printf '"%s",' "${precached[@]}")
sed -i \
  -e "s|^const VERSION = .*;|const VERSION = \"${version}\";|" \
  -e "s|^const PRECACHE = .*;|const PRECACHE = [${list%,}];|" \
  sw.js
grep -q "\"${version}\"" sw.js || { echo "sw.js was not rewritten" >&2; exit 1; }
echo "service worker version ${version}: ${#precached[@]} of ${#files[@]} files precached"
