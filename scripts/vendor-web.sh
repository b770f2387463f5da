#!/usr/bin/env bash
# The npm libraries of the served pages, pinned, under web/vendor/<package>/ (committed: the
# build and the server never touch the network).
#   scripts/vendor-web.sh           re-fetch the pinned versions (npm pack) and install them
#   scripts/vendor-web.sh --check   check the committed files against the pinned sha256 (offline)
# Either way a file whose sha256 differs from the pin is an error (exit 1).
set -euo pipefail
cd "$(dirname "$0")/.."

# package@version | sha256 of the npm tarball | file in the tarball | sha256 of that file
pins=(
  "qrcode-generator@2.0.4|02e2e18a99a90b02dad940851f59b7c3c5fd1ab79cbdece8595cb06328878159|package/dist/qrcode.js|79ec86f82856005b1c887905cfccfcfbec3821ca61c7fd5a952faa5f778f791c"
)

sha() { sha256sum "$1" | cut -d' ' -f1; }

check_only=0
[ "${1:-}" = "--check" ] && check_only=1

work=""
trap '[ -n "$work" ] && rm -rf "$work"' EXIT
status=0
for pin in "${pins[@]}"; do
  IFS='|' read -r spec tar_sha member member_sha <<<"$pin"
  name=${spec%@*}
  dest="web/vendor/$name/$(basename "$member")"
  if [ "$check_only" -eq 0 ]; then
    [ -n "$work" ] || work=$(mktemp -d)
    (cd "$work" && npm pack --silent "$spec" >/dev/null)
    tarball="$work/${name}-${spec#*@}.tgz"
    if [ "$(sha "$tarball")" != "$tar_sha" ]; then
      echo "vendor-web: $spec: the tarball's sha256 is $(sha "$tarball"), pinned $tar_sha" >&2
      exit 1
    fi
    tar -xzf "$tarball" -C "$work" "$member"
    mkdir -p "$(dirname "$dest")"
    cp "$work/$member" "$dest"
    rm -rf "$work/package"
  fi
  if [ ! -f "$dest" ]; then
    echo "vendor-web: $dest is missing (run scripts/vendor-web.sh)" >&2
    status=1
  elif [ "$(sha "$dest")" != "$member_sha" ]; then
    echo "vendor-web: $dest: sha256 $(sha "$dest"), pinned $member_sha" >&2
    status=1
  elif [ ! -f "web/vendor/$name/LICENSE" ]; then
    echo "vendor-web: web/vendor/$name/LICENSE is missing" >&2
    status=1
  else
    echo "vendor-web: $spec ok ($dest)"
  fi
done
exit $status
