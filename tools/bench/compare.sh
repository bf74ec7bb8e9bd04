#!/usr/bin/env bash
# servolab's closed-loop step (`servolab bench … --json`, key sim_step_ns) against MuJoCo's
# mj_step (mj_step_bench.c), run alternately, three rounds per model; prints the ratios
# servolab / MuJoCo (below 1: servolab is faster). See README.md in this folder.
#
#   tools/bench/compare.sh [MODEL.urdf …]     (default: the UR5 and the Panda of examples/urdf/)
#
# Environment: MJ_VENV (default ~/.cache/servolab-peers/mujoco/venv; created with
# `pip install mujoco` when missing), ROUNDS (default 3), SERVOLAB (default: build
# target/release/servolab with cargo), BUILD (where the C timer goes, default
# target/mj_step_bench).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
venv=${MJ_VENV:-$HOME/.cache/servolab-peers/mujoco/venv}
rounds=${ROUNDS:-3}
build=${BUILD:-$root/target/mj_step_bench}

if [ ! -x "$venv/bin/python" ]; then
  echo "creating $venv (pip install mujoco)" >&2
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q mujoco
fi
py="$venv/bin/python"
mj=$("$py" -c 'import mujoco, os; print(os.path.dirname(mujoco.__file__))')
lib=$(cd "$mj" && ls libmujoco.so* | head -n 1)
[ -n "$lib" ] || { echo "no libmujoco.so in $mj" >&2; exit 1; }

mkdir -p "$build"
timer="$build/mj_step_bench"
# -O2 and no -march=native, like a default `cargo build --release` (and the Pinocchio timer)
gcc -O2 -std=c11 -D_POSIX_C_SOURCE=200809L -o "$timer" "$here/mj_step_bench.c" \
  -I"$mj/include" -L"$mj" -l:"$lib" -Wl,-rpath,"$mj" -lm

if [ -z "${SERVOLAB:-}" ]; then
  (cd "$root" && cargo build --release -q -p servolab-cli)
  SERVOLAB="$root/target/release/servolab"
fi

if [ $# -eq 0 ]; then
  set -- "$root/examples/urdf/ur5_robot.urdf" "$root/examples/urdf/panda.urdf"
fi

echo "MuJoCo $("$py" -c 'import mujoco; print(mujoco.__version__)') ($mj/$lib); servolab $SERVOLAB"
printf '%-18s %5s %12s %12s %8s\n' model round mj_step_ns sim_step_ns ratio
summary=""
for model in "$@"; do
  ratios=()
  for r in $(seq 1 "$rounds"); do
    mjo=$("$timer" "$model")
    slo=$("$SERVOLAB" bench "$model" --json 2>/dev/null)
    line=$("$py" - "$mjo" "$slo" <<'EOF'
import json, sys
mj, sl = json.loads(sys.argv[1]), json.loads(sys.argv[2])
a, b = mj["mj_step_ns"], sl["sim_step_ns"]
print(f"{a:.1f} {b:.1f} {b / a:.3f}")
EOF
)
    read -r a b ratio <<<"$line"
    ratios+=("$ratio")
    printf '%-18s %5s %12s %12s %8s\n' "$(basename "$model")" "$r" "$a" "$b" "$ratio"
  done
  med=$(printf '%s\n' "${ratios[@]}" | sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}')
  summary+=$(printf '%-18s median ratio sim_step / mj_step = %s' "$(basename "$model")" "$med")$'\n'
done
echo
printf '%s' "$summary"
