#!/usr/bin/env bash
# Installs the build into a fresh temporary prefix (cmake --install --prefix) and runs the
# INSTALLED programs from there, from another folder, with a PATH that has no build tree:
# version, a conversion checked against awk's own computation, the shipped exercises and
# lesson, the desktop entry and icons, and no build-tree path in any RPATH/RUNPATH. Then the
# prefix is moved and the programs run again (nothing may point back to where it was built).
#
# usage: install_prefix_test.sh CMAKE BUILD_DIR SOURCE_DIR VERSION WITH_GUI(ON|OFF)
set -euo pipefail
cmake=$1 build=$2 source=$3 version=$4 with_gui=$5

tmp=$(mktemp -d "${TMPDIR:-/tmp}/rotlab-install-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
pass() { echo "ok: $*"; }

if ! "$cmake" --install "$build" --prefix "$prefix" > "$tmp/install.log" 2>&1; then
  cat "$tmp/install.log" >&2
  echo "FAIL: cmake --install $build --prefix $prefix" >&2
  exit 1
fi
pass "cmake --install into $prefix ($(grep -c '^-- Installing' "$tmp/install.log") files)"

cd "$tmp"
export PATH=/usr/local/bin:/usr/bin:/bin
export LC_ALL=C.UTF-8

# Numbers equal within tol (awk does the arithmetic; mawk and gawk both have sin/cos/atan2).
close() { awk -v a="$1" -v b="$2" -v tol="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= tol) }'; }

check_programs() {  # $1 = prefix to run from, $2 = what to call it in messages
  local p=$1 where=$2 out
  local rotlab=$p/bin/rotlab
  [ -x "$rotlab" ] || { fail "$where: $rotlab missing"; return; }

  out=$("$rotlab" --version 2>&1) || fail "$where: rotlab --version exit $?"
  [ "$out" = "rotlab $version" ] && pass "$where: rotlab --version = '$out'" ||
    fail "$where: rotlab --version printed '$out', expected 'rotlab $version'"

  # 80 deg about (1,1,1)/sqrt(3): q = (cos 40 deg, sin 40 deg (1,1,1)/sqrt(3)) by eq. (34).
  out=$("$rotlab" convert --axis-angle 1,1,1,80 --to quat --json 2>&1) || fail "$where: convert exit $?"
  local nums
  nums=$(printf '%s\n' "$out" | sed -n 's/.*"quaternion":\[\([^]]*\)\].*/\1/p' | tr ',' ' ')
  read -r qw qx qy qz <<< "$nums" || true
  local ew ev
  ew=$(awk 'BEGIN { printf "%.17g", cos(40 * atan2(0, -1) / 180) }')
  ev=$(awk 'BEGIN { printf "%.17g", sin(40 * atan2(0, -1) / 180) / sqrt(3) }')
  if [ -n "${qz:-}" ] && close "$qw" "$ew" 1e-12 && close "$qx" "$ev" 1e-12 && close "$qy" "$ev" 1e-12 &&
     close "$qz" "$ev" 1e-12; then
    pass "$where: convert 80 deg about (1,1,1) = ($qw, $qx, $qy, $qz)"
  else
    fail "$where: convert printed '$out', expected w = $ew and x = y = z = $ev"
  fi

  # The shipped exercise file: ZXZ angles of the same rotation, from Rodrigues' matrix
  # (R = c I + s K + (1 - c) n n^T) and beta = acos(R33), alpha = atan2(R13, -R23),
  # gamma = atan2(R31, R32), all in awk.
  local exercises=$p/share/rotlab/examples/exercises/lecture.json expected
  [ -f "$exercises" ] || fail "$where: $exercises missing"
  expected=$(awk 'BEGIN {
      pi = atan2(0, -1); a = 80 * pi / 180; c = cos(a); s = sin(a); t = 1 - c; n = 1 / sqrt(3)
      r13 = t * n * n + s * n; r23 = t * n * n - s * n; r31 = t * n * n - s * n; r32 = t * n * n + s * n
      r33 = c + t * n * n
      printf "(%.4f°, %.4f°, %.4f°)", atan2(r13, -r23) * 180 / pi, atan2(sqrt(r31 * r31 + r32 * r32), r33) * 180 / pi,
             atan2(r31, r32) * 180 / pi }')
  out=$("$rotlab" exercise solve "$exercises:euler-80" 2>&1) || fail "$where: exercise solve exit $?"
  if printf '%s\n' "$out" | grep -qF "answer: (α, β, γ) = $expected"; then
    pass "$where: exercise solve lecture.json:euler-80 answers $expected"
  else
    fail "$where: exercise solve on the installed lecture.json: no 'answer: (α, β, γ) = $expected' in:"$'\n'"$out"
  fi

  # The shipped lesson: installed beside the program and found there.
  local lesson=$p/share/rotlab/lessons/lecture.md
  if [ ! -f "$lesson" ]; then
    fail "$where: $lesson is not installed"
  elif out=$("$rotlab" lesson check "$lesson" 2>&1); then
    pass "$where: rotlab lesson check on the installed lecture.md"
  else
    fail "$where: rotlab lesson check $lesson failed: $out"
  fi
  # The shipped lesson is found beside the program (../share/rotlab), not in the source tree.
  out=$("$rotlab" lesson list 2>&1 | head -1) || true
  case "$out" in
    "$lesson:"*) pass "$where: rotlab lesson list finds $lesson" ;;
    *) fail "$where: rotlab lesson list should name $lesson first, printed: $out" ;;
  esac

  # A rotlab built with the server lists `serve` and hands it over to the rotlab-serve beside it.
  if "$rotlab" --help 2>&1 | grep -qE '^ +serve '; then
    [ -x "$p/bin/rotlab-serve" ] || fail "$where: rotlab --help lists serve, but $p/bin/rotlab-serve is missing"
    out=$("$rotlab" serve --help 2>&1) || fail "$where: rotlab serve --help exit $?"
    printf '%s\n' "$out" | grep -q "Usage: rotlab serve" && pass "$where: rotlab serve --help reaches the installed rotlab-serve" ||
      fail "$where: rotlab serve --help printed: $out"
  fi

  if [ "$with_gui" = ON ]; then
    local gui=$p/bin/rotlab-gui
    [ -x "$gui" ] || { fail "$where: $gui missing"; return; }
    # --version and --help print before any window or display is needed.
    out=$(QT_QPA_PLATFORM=offscreen "$gui" --version 2>&1) || fail "$where: rotlab-gui --version exit $?"
    printf '%s\n' "$out" | grep -qF "$version" && pass "$where: rotlab-gui --version = '$out'" ||
      fail "$where: rotlab-gui --version printed '$out', expected the version $version"
    # `rotlab gui` hands over to the rotlab-gui beside it, i.e. the installed one.
    out=$(QT_QPA_PLATFORM=offscreen "$rotlab" gui --help 2>&1) || fail "$where: rotlab gui --help exit $?"
    printf '%s\n' "$out" | grep -q "usage: rotlab-gui" && pass "$where: rotlab gui --help reaches the installed rotlab-gui" ||
      fail "$where: rotlab gui --help printed: $out"
  fi
}

check_programs "$prefix" "installed"

# Desktop entry and icons (with the GUI only: the entry starts rotlab-gui).
desktop=$prefix/share/applications/rotlab.desktop
svg=$prefix/share/icons/hicolor/scalable/apps/rotlab.svg
png=$prefix/share/icons/hicolor/256x256/apps/rotlab.png
if [ "$with_gui" = ON ]; then
  if [ -f "$desktop" ]; then
    if out=$(desktop-file-validate "$desktop" 2>&1) && ! printf '%s\n' "$out" | grep -q "error:"; then
      pass "desktop-file-validate rotlab.desktop"
    else
      fail "desktop-file-validate: $out"
    fi
    grep -qx 'Exec=rotlab-gui %f' "$desktop" || fail "rotlab.desktop: no line 'Exec=rotlab-gui %f'"
    grep -qx 'Icon=rotlab' "$desktop" || fail "rotlab.desktop: no line 'Icon=rotlab'"
    grep -qx 'Categories=Education;Science;Math;' "$desktop" || fail "rotlab.desktop: Categories"
  else
    fail "$desktop missing"
  fi
  { [ -f "$svg" ] && grep -q '<svg' "$svg"; } && pass "scalable icon rotlab.svg" || fail "$svg missing or not SVG"
  if [ -f "$png" ]; then
    # PNG: 8-byte signature, then the IHDR chunk with width and height as big-endian 32-bit.
    sig=$(od -An -tx1 -N8 "$png" | tr -d ' \n')
    size=$(od -An -tu1 -j16 -N8 "$png" | awk '{ printf "%dx%d", (($1*256+$2)*256+$3)*256+$4, (($5*256+$6)*256+$7)*256+$8 }')
    { [ "$sig" = 89504e470d0a1a0a ] && [ "$size" = 256x256 ]; } && pass "256x256/apps/rotlab.png is a 256x256 PNG" ||
      fail "$png: signature $sig, size $size (expected a 256x256 PNG)"
  else
    fail "$png missing"
  fi
else
  [ ! -e "$desktop" ] && pass "no desktop entry without the GUI" || fail "desktop entry installed without rotlab-gui"
fi
[ -f "$prefix/share/doc/rotlab/README.md" ] && pass "share/doc/rotlab/README.md" || fail "README.md not installed"
[ -f "$prefix/share/man/man1/rotlab.1" ] && grep -qF "rotlab $version" "$prefix/share/man/man1/rotlab.1" &&
  pass "man page with version $version" || fail "share/man/man1/rotlab.1 missing or without the version"

# No RPATH/RUNPATH may point into the build or source tree (the installed programs would then
# load libraries from there, or break when it is gone).
for exe in "$prefix"/bin/*; do
  dyn=$(readelf -d "$exe" 2>&1) || { fail "readelf -d $exe: $dyn"; continue; }
  paths=$(printf '%s\n' "$dyn" | grep -E '\((RPATH|RUNPATH)\)' || true)
  if printf '%s\n' "$paths" | grep -qF -e "$build" -e "$source"; then
    fail "$(basename "$exe") has a build-tree RPATH/RUNPATH: $paths"
  else
    pass "$(basename "$exe"): no build-tree RPATH/RUNPATH${paths:+ ($paths)}"
  fi
done

# Relocatable: the same files somewhere else still work (data is found beside the program).
mv "$prefix" "$tmp/moved"
check_programs "$tmp/moved" "moved"

if [ "$fails" -ne 0 ]; then
  echo "$fails check(s) failed" >&2
  exit 1
fi
echo "all install checks passed"
