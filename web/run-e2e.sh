#!/usr/bin/env bash
# The lab's page checks: the committed bundle matches its sources, then the end-to-end tests
# in headless Chromium against the built `servolab lab` (screenshots: target/lab-screenshots/).
#
#   web/run-e2e.sh        # npm ci when web/node_modules is missing, cargo build --release, node --test
#
# Needs Node.js 20+ with npm, and Debian's chromium at /usr/bin/chromium (or $CHROMIUM):
# `apt-get install -y chromium` where it is missing. SERVOLAB_BIN overrides the binary.
set -euo pipefail
cd "$(dirname "$0")"
if [[ ! -d node_modules ]]; then
    npm ci --no-audit --no-fund
fi
node build.mjs --check
if [[ -z "${SERVOLAB_BIN:-}" ]]; then
    # optimized: an unoptimized build takes seconds per Puma design and over a minute per run
    (cd .. && cargo build --quiet --release -p servolab-cli)
    SERVOLAB_BIN="$(cd .. && cargo metadata --format-version 1 --no-deps | node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>console.log(JSON.parse(s).target_directory))')/release/servolab"
    export SERVOLAB_BIN
fi
node --test tests/
