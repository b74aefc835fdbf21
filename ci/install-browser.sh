#!/usr/bin/env bash
# Installs what crates/viz/tests/report_browser.rs needs: headless Chromium (Debian package,
# only when /usr/bin/chromium is missing) and playwright-core (npm ci from the committed lock
# file in crates/viz/tests/browser). Called by .ci/run; safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ ! -x /usr/bin/chromium ]]; then
  echo "== installing chromium"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium >/dev/null
fi

echo "== npm ci (crates/viz/tests/browser)"
(cd crates/viz/tests/browser && npm ci --no-audit --no-fund --loglevel=error)
