#!/usr/bin/env bash
# Installs every Debian 12 package rotlab needs to build, test and run.
# Idempotent: when everything is present it only checks and returns (a second or so).
set -euo pipefail

packages=(
  # build
  cmake ninja-build g++ pkg-config
  # lib/ and the CLI
  libglm-dev libcli11-dev nlohmann-json3-dev
  # tests and benchmarks (Eigen is used by the tests only, as an independent cross-check)
  libgtest-dev libbenchmark-dev libeigen3-dev
  # rotlab serve: the HTTP server (cpp-httplib, compiled; its TLS via OpenSSL), the class's SQLite db
  libcpp-httplib-dev libssl-dev libsqlite3-dev
  # ui/: Qt6 widgets and Debian's VTK 9.1 (its Qt5 module is never linked)
  qt6-base-dev libqt6opengl6-dev libvtk9-dev
  # headless GUI runs and tests
  xvfb xauth
  # install and package (tests/install): dpkg-shlibdeps for the .deb's Depends, desktop-file-validate
  dpkg-dev desktop-file-utils
  # CI's sanitizer build (preset asan-gui): clang with its ASan/UBSan/libFuzzer runtimes
  clang libclang-rt-14-dev
  # tests/tools: the SciPy snippets run in Debian's Python with SciPy; the three.js snippets in
  # node (three itself comes from the npm registry at test time; without npm that test is skipped)
  python3-scipy nodejs
  # tests/browser: rotlab serve's pages in a real browser: headless Chromium, its WebDriver
  # (/usr/bin/chromedriver) and Selenium to drive it from Debian's python3 (else that test is skipped)
  chromium chromium-driver python3-selenium
  # tests/gui/lesson: the exported lesson pictures are read back by OCR to check that no exercise
  # step shows its answer's numbers (tesseract-ocr-eng, the English data, comes with it)
  tesseract-ocr
  # tests of the vector figures and the PDF handout: rasterize the SVG (rsvg-convert) and the PDF
  # (pdftoppm), list a PDF's images (pdfimages), read its text and pages (pdftotext, pdfinfo), and
  # compile the TikZ figure with pdflatex (TikZ is in texlive-pictures)
  librsvg2-bin poppler-utils texlive-latex-base texlive-pictures
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
