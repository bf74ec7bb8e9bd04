#!/usr/bin/env bash
# The lab's page checks: the committed bundle matches its sources, then the end-to-end tests
# in headless Chromium against the built `servolab lab` (screenshots: target/lab-screenshots/).
#
#   web/run-e2e.sh        # npm ci when web/node_modules is missing, cargo build, node --test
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
    (cd .. && cargo build --quiet -p servolab-cli)
    SERVOLAB_BIN="$(cd .. && cargo metadata --format-version 1 --no-deps | node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>console.log(JSON.parse(s).target_directory))')/debug/servolab"
    export SERVOLAB_BIN
fi
node --test tests/
