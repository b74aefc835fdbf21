#!/usr/bin/env bash
# Regenerates the pictures in docs/: plans the bundled `default` scenario (the README's first
# command, with PNG figures), copies every static figure to docs/figures/, and takes
# whole-page screenshots of its report.html at 800 and 1600 px (headless Chromium and
# playwright-core, as installed by ci/install-browser.sh).
# Usage: bash docs/make-screenshots.sh   (from anywhere; takes a few minutes)
#        FIREPATH=target/debug/firepath bash docs/make-screenshots.sh
set -euo pipefail
cd "$(dirname "$0")/.."
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
# FIREPATH=path/to/firepath uses that binary instead of building the release one.
if [[ -n "${FIREPATH:-}" ]]; then
  "$FIREPATH" plan default --figures png --out "$out/run"
else
  cargo run --release -q -p firepath -- plan default --figures png --out "$out/run"
fi
mkdir -p docs/figures
for f in 3d top side convergence; do
  cp "$out/run/figures/$f.png" "docs/figures/default-$f.png"
done
for d in "$out"/run/uav*/; do
  u="$(basename "$d")"
  cp "$d/front.png" "docs/figures/default-$u-front.png"
done
cp docs/figures/default-top.png docs/default-top.png
node crates/viz/tests/browser/screenshot.mjs "$out/run/report.html" "$PWD/docs/figures/default-report" 800 1600
ls -l docs/figures
