#!/usr/bin/env bash
# shr launch and data-parallel train-policy, processes on 127.0.0.1.
#   data_parallel_training.sh SHR PYTHON OUT_DIR CASE (PYTHON with numpy)
# CASE:
#   matches_one_process: 2 ranks (shr launch) write the weights of 1 process on the same
#     batches, within 1e-5, and the same training.csv but for the seconds;
#   killed_rank: rank 1 killed (SIGKILL) after a checkpoint: rank 0 stops by itself within 30 s
#     with an error saying so, and --resume on 2 ranks finishes the run;
#   failed_rank_stops_the_launch: a rank that fails ends the launch with its status.
set -euo pipefail
shr=$(realpath "$1") python=$2 out=$3 case=$4
rm -rf "$out" && mkdir -p "$out" && cd "$out"
small=(--synthetic 8 --batch 4 --iterations 1 --validation-count 2)

# The largest difference between two policy.json's weights (their .npy files).
max_difference() {
  "$python" - "$1" "$2" <<'PY'
import json, os, sys
import numpy as np
def weights(path):
    doc = json.load(open(path))
    return np.load(os.path.join(os.path.dirname(path), doc["weights"]))
a, b = weights(sys.argv[1]), weights(sys.argv[2])
assert a.shape == b.shape, (a.shape, b.shape)
print(f"{np.abs(a - b).max():.3g}")
PY
}

case $case in
matches_one_process)
  "$shr" train-policy --out one "${small[@]}" --steps 3 --epochs 3 --threads 2 > one.log
  "$shr" launch --nproc 2 -- train-policy --out two "${small[@]}" --steps 3 --epochs 3 --threads 1 > two.log
  d=$(max_difference one/policy.json two/policy.json)
  "$python" -c "import sys; sys.exit(0 if float('$d') < 1e-5 else 1)" ||
    { echo "2 ranks differ from 1 process by $d"; exit 1; }
  cut -d, -f1,3- one/training.csv > one.csv && cut -d, -f1,3- two/training.csv > two.csv
  diff one.csv two.csv
  echo "2 ranks = 1 process within 1e-5 (largest difference $d); training.csv the same"
  ;;
killed_rank)
  port=$("$python" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  run=(train-policy --out run "${small[@]}" --steps 10 --epochs 100 --threads 1)
  RANK=0 WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=$port "$shr" "${run[@]}" > rank0.log 2> rank0.err &
  rank0=$!
  RANK=1 WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=$port "$shr" "${run[@]}" > rank1.log 2>&1 &
  rank1=$!
  for _ in $(seq 600); do [[ -e run/checkpoint/state.json ]] && break; sleep 0.05; done
  [[ -e run/checkpoint/state.json ]] || { echo "no checkpoint after 30 s"; exit 1; }
  kill -KILL $rank1
  wait $rank1 2> /dev/null || true
  start=$SECONDS
  for _ in $(seq 300); do kill -0 $rank0 2> /dev/null || break; sleep 0.1; done
  if kill -0 $rank0 2> /dev/null; then kill -KILL $rank0; echo "rank 0 still running 30 s after rank 1 died"; exit 1; fi
  status=0; wait $rank0 || status=$?
  ((status != 0)) || { echo "rank 0 finished the run without rank 1"; exit 1; }
  grep -q "rank 0 of 2: .* failed (.*another process of the run stopped" rank0.err ||
    { echo "rank 0's error does not say what happened:"; cat rank0.err; exit 1; }
  echo "rank 0 stopped $((SECONDS - start)) s after rank 1 was killed, status $status: $(tail -1 rank0.err)"
  "$shr" launch --nproc 2 -- "${run[@]}" --resume > resumed.log
  grep "resumed from" resumed.log
  [[ $(tail -n +2 run/training.csv | cut -d, -f1 | tr '\n' ' ') == "$(seq -s ' ' 100) " ]] ||
    { echo "training.csv does not hold epochs 1 to 100 once each"; exit 1; }
  tail -1 resumed.log
  ;;
failed_rank_stops_the_launch)
  status=0
  "$shr" launch --nproc 2 -- train-policy --out none 2> err || status=$?
  cat err
  echo "exit=$status"
  ;;
esac
