#!/usr/bin/env bash
# Runs servolab's fuzz targets (issue 7), two at a time, each for SECONDS.
#
#   fuzz/run.sh [SECONDS_PER_TARGET] [TARGET...]     # default: 600 s, every target
#
# Needs a nightly toolchain (`rustup toolchain install nightly`) and `cargo install cargo-fuzz`.
# Each target starts from fuzz/corpus/TARGET/, which is filled first from the repository's
# own files (examples/ including examples/urdf/, the test data) and fuzz/seeds/TARGET/; the corpus
# grows there and is not committed. A crash, a panic, an input slower than TIMEOUT seconds
# (a hang) or one using more than RSS_MB of memory is a failure: its input is kept under
# fuzz/artifacts/TARGET/, reproduce it with `cargo +nightly fuzz run TARGET FILE`, minimise it
# with `cargo +nightly fuzz tmin TARGET FILE`. Exits 1 if any target failed.
#
# Environment: JOBS (targets at once, default 2), TIMEOUT (s per input, default 10),
# MAX_LEN (bytes per input, default 65536), RSS_MB (default 2048).
set -euo pipefail

FUZZ_DIR=$(cd "$(dirname "$0")" && pwd)
ROOT=$(dirname "$FUZZ_DIR")
SECONDS_PER_TARGET=${1:-600}
shift || true
ALL_TARGETS=(urdf dh scenario program dynamics)
if (($#)); then TARGETS=("$@"); else TARGETS=("${ALL_TARGETS[@]}"); fi
JOBS=${JOBS:-2}
TIMEOUT=${TIMEOUT:-10}
MAX_LEN=${MAX_LEN:-65536}
RSS_MB=${RSS_MB:-2048}
TRIPLE=x86_64-unknown-linux-gnu
BIN_DIR=$FUZZ_DIR/target/$TRIPLE/release
LOG_DIR=$FUZZ_DIR/logs

case $SECONDS_PER_TARGET in
'' | *[!0-9]*)
    echo "usage: fuzz/run.sh [SECONDS_PER_TARGET] [TARGET...] (targets: ${ALL_TARGETS[*]})" >&2
    exit 2
    ;;
esac
for t in "${TARGETS[@]}"; do
    [[ " ${ALL_TARGETS[*]} " == *" $t "* ]] || {
        echo "unknown target '$t' (targets: ${ALL_TARGETS[*]})" >&2
        exit 2
    }
done

# The seed files of a target: the repository's inputs of its format.
seeds() {
    case $1 in
    urdf) ls "$ROOT"/examples/urdf/*.urdf "$ROOT"/crates/servolab/tests/data/random/*.urdf ;;
    dh) ls "$ROOT"/examples/*.toml "$ROOT"/examples/drives/*.toml "$ROOT"/crates/servolab/src/model/builtin/*.toml ;;
    scenario) ls "$ROOT"/examples/scenarios/*.toml "$ROOT"/examples/tracking.toml ;;
    program) ls "$ROOT"/examples/programs/*.toml ;;
    dynamics) ;; # JSON lines with a leading flag byte: fuzz/seeds/dynamics/ only
    esac 2>/dev/null || true
    if [[ -d $FUZZ_DIR/seeds/$1 ]]; then
        find "$FUZZ_DIR/seeds/$1" -type f
    fi
}

echo "building the fuzz targets (optimised, debug assertions and overflow checks on)"
(cd "$ROOT" && cargo +nightly fuzz build --sanitizer none) || exit 1

mkdir -p "$LOG_DIR"
run_one() {
    local t=$1 corpus=$FUZZ_DIR/corpus/$1 artifacts=$FUZZ_DIR/artifacts/$1/
    mkdir -p "$corpus" "$artifacts"
    seeds "$t" | while read -r f; do cp "$f" "$corpus/seed-$(basename "$f")"; done
    local rc=0 start=$SECONDS
    "$BIN_DIR/$t" "$corpus" -artifact_prefix="$artifacts" -max_total_time="$SECONDS_PER_TARGET" \
        -max_len="$MAX_LEN" -timeout="$TIMEOUT" -rss_limit_mb="$RSS_MB" -print_final_stats=1 \
        >"$LOG_DIR/$t.log" 2>&1 || rc=$?
    echo "$((SECONDS - start))" >"$LOG_DIR/$t.time"
    echo "$rc" >"$LOG_DIR/$t.rc"
}

echo "fuzzing ${TARGETS[*]} for ${SECONDS_PER_TARGET} s each, $JOBS at a time (logs in fuzz/logs/)"
running=0
for t in "${TARGETS[@]}"; do
    if ((running >= JOBS)); then
        wait -n || true
        running=$((running - 1))
    fi
    rm -f "$LOG_DIR/$t.rc" "$LOG_DIR/$t.time"
    run_one "$t" &
    running=$((running + 1))
done
wait

status=0
printf '\n%-10s %8s %12s %8s %8s  %s\n' target time_s executions exec/s corpus result
for t in "${TARGETS[@]}"; do
    log=$LOG_DIR/$t.log
    stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -1; }
    execs=$(stat number_of_executed_units)
    rate=$(stat average_exec_per_sec)
    secs=$(cat "$LOG_DIR/$t.time" 2>/dev/null || echo "?")
    corpus=$(find "$FUZZ_DIR/corpus/$t" -type f | wc -l)
    rc=$(cat "$LOG_DIR/$t.rc" 2>/dev/null || echo "?")
    found=$(grep -o "Test unit written to .*" "$log" | sed 's/Test unit written to //' || true)
    if [[ $rc == 0 && -z $found ]]; then
        result=ok
    else
        result="FAILED (exit $rc)"
        status=1
    fi
    printf '%-10s %8s %12s %8s %8s  %s\n' "$t" "${secs:-?}" "${execs:-?}" "${rate:-?}" "$corpus" "$result"
    for a in $found; do
        echo "           artifact: ${a#"$ROOT"/}"
    done
    if [[ $rc != 0 ]]; then
        grep -m1 -E "panicked at|==ERROR|ALARM: working on the last Unit|out-of-memory" "$log" | sed 's/^/           /' || true
    fi
done
exit $status
