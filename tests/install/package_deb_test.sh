#!/usr/bin/env bash
# Builds the Debian package with CPack into a temporary folder and checks it from the
# outside: its control fields (name, version, section, maintainer), that Depends lists the
# runtime packages dpkg-shlibdeps found (libc6, libstdc++6; with the GUI Qt6 and VTK) and no
# -dev package, that it holds the agreed layout under /usr, and that the programs unpacked
# from it (dpkg-deb -x, no root needed) run.
#
# With `rotlab serve` built, the packaged rotlab serves the packaged exercise file on a free
# port, prints its two URLs and stops on SIGTERM with exit 0.
#
# usage: package_deb_test.sh CPACK BUILD_DIR VERSION WITH_GUI(ON|OFF) [WITH_SERVE(ON|OFF)]
set -euo pipefail
cpack=$1 build=$2 version=$3 with_gui=$4 with_serve=${5:-OFF}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/rotlab-package-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
pass() { echo "ok: $*"; }

if ! "$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/out" > "$tmp/cpack.log" 2>&1; then
  cat "$tmp/cpack.log" >&2
  echo "FAIL: cpack -G DEB" >&2
  exit 1
fi
shopt -s nullglob
debs=("$tmp"/out/rotlab_*.deb)
[ ${#debs[@]} -eq 1 ] || { ls -l "$tmp/out" >&2; echo "FAIL: expected one rotlab_*.deb" >&2; exit 1; }
deb=${debs[0]}
pass "cpack built $(basename "$deb") ($(stat -c %s "$deb") bytes)"

field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = rotlab ] && pass "Package: rotlab" || fail "Package: $(field Package)"
[ "$(field Version)" = "$version" ] && pass "Version: $version" || fail "Version: $(field Version), expected $version"
case "$(field Section)" in education | science) pass "Section: $(field Section)" ;; *) fail "Section: $(field Section)" ;; esac
[ -n "$(field Maintainer)" ] && pass "Maintainer: $(field Maintainer)" || fail "no Maintainer"
[ -n "$(field Description)" ] || fail "no Description"

depends=$(field Depends)
echo "Depends: $depends"
# One package name per comma-separated entry (alternatives and version constraints dropped).
names=$(printf '%s\n' "$depends" | tr ',' '\n' | sed 's/|.*//; s/(.*//; s/[[:space:]]//g' | sed '/^$/d')
has() { printf '%s\n' "$names" | grep -qx "$1"; }
required=(libc6 libstdc++6 libgcc-s1)
[ "$with_gui" = ON ] && required+=(libqt6core6 libqt6gui6 libqt6widgets6 libqt6opengl6 libvtk9.1)
[ "$with_serve" = ON ] && required+=(libsqlite3-0 libssl3)
for p in "${required[@]}"; do has "$p" && pass "Depends has $p" || fail "Depends lacks $p"; done
dev=$(printf '%s\n' "$names" | grep -E -- '-dev$' || true)
[ -z "$dev" ] && pass "no -dev package in Depends" || fail "Depends has development packages: $dev"
# Every dependency is a package this machine knows (dpkg-shlibdeps resolved real files).
for p in $names; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || fail "Depends names $p, which is not installed here"
done

contents=$(dpkg-deb -c "$deb" | awk '{ print $6 }')
expect=(./usr/bin/rotlab ./usr/share/rotlab/examples/exercises/lecture.json ./usr/share/rotlab/lessons/lecture.md
        ./usr/share/doc/rotlab/README.md
        ./usr/share/man/man1/rotlab.1)
[ "$with_serve" = ON ] && expect+=(./usr/bin/rotlab-serve)
[ "$with_gui" = ON ] && expect+=(./usr/bin/rotlab-gui ./usr/share/applications/rotlab.desktop
                                 ./usr/share/icons/hicolor/scalable/apps/rotlab.svg
                                 ./usr/share/icons/hicolor/256x256/apps/rotlab.png)
for f in "${expect[@]}"; do
  printf '%s\n' "$contents" | grep -qxF "$f" && pass "contains $f" || fail "does not contain $f"
done
outside=$(printf '%s\n' "$contents" | grep -v -e '^\./$' -e '^\./usr/' || true)
[ -z "$outside" ] && pass "everything under /usr" || fail "files outside /usr: $outside"

dpkg-deb -x "$deb" "$tmp/root"
out=$("$tmp/root/usr/bin/rotlab" --version 2>&1) && [ "$out" = "rotlab $version" ] &&
  pass "unpacked rotlab --version = '$out'" || fail "unpacked rotlab --version: '$out'"
if [ "$with_serve" = ON ]; then
  has_httplib=$(printf '%s\n' "$names" | grep -E '^libcpp-httplib' || true)
  [ -n "$has_httplib" ] && pass "Depends has $has_httplib" || fail "Depends lacks libcpp-httplib*"
  "$tmp/root/usr/bin/rotlab" serve \
    --exercises "$tmp/root/usr/share/rotlab/examples/exercises/lecture.json" --db "$tmp/serve.sqlite" --port 0 \
    > "$tmp/serve.out" 2> "$tmp/serve.err" &
  serve_pid=$!
  for _ in $(seq 100); do [ "$(wc -l < "$tmp/serve.out")" -ge 2 ] && break; sleep 0.1; done
  if grep -qE '^student: http://127\.0\.0\.1:[0-9]+/$' "$tmp/serve.out" &&
     grep -qE '^teacher: http://127\.0\.0\.1:[0-9]+/teacher\?token=t-[0-9a-f]{32}$' "$tmp/serve.out"; then
    pass "unpacked rotlab serve prints: $(head -1 "$tmp/serve.out")"
  else
    fail "unpacked rotlab serve printed: $(cat "$tmp/serve.out" "$tmp/serve.err")"
  fi
  kill -TERM "$serve_pid"
  status=0
  wait "$serve_pid" || status=$?
  [ "$status" -eq 0 ] && pass "unpacked rotlab serve stops on SIGTERM with exit 0" || fail "rotlab serve exit $status after SIGTERM"
fi
if [ "$with_gui" = ON ]; then
  out=$(QT_QPA_PLATFORM=offscreen "$tmp/root/usr/bin/rotlab-gui" --version 2>&1) &&
    printf '%s\n' "$out" | grep -qF "$version" && pass "unpacked rotlab-gui --version = '$out'" ||
    fail "unpacked rotlab-gui --version: '$out'"
fi

if [ "$fails" -ne 0 ]; then
  echo "$fails check(s) failed" >&2
  exit 1
fi
echo "all package checks passed"
