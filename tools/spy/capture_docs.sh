#!/usr/bin/env bash
# Screen captures of the spy for docs/spy/: starts the local stack (./magfloor up), runs the spy in a tmux pane of
# 160 columns, and saves what a person sees for `topics verbose`, `show mf/pose` and `health`.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BIN="${MAGFLOOR_BUILD_DIR:-$ROOT/build}/bin"
OUT="$ROOT/docs/spy"
mkdir -p "$OUT"
"$BIN/magfloor-launch" --root "$ROOT" >/tmp/magfloor-capture-up.log 2>&1 &
UP=$!
SESSION="magfloor-spy-capture-$$"
cleanup() { tmux kill-session -t "$SESSION" 2>/dev/null || true; kill "$UP" 2>/dev/null || true; wait "$UP" 2>/dev/null || true; }
trap cleanup EXIT
sleep 12  # lift-off
tmux new-session -d -s "$SESSION" -x 160 -y 60
sleep 1  # the shell in the pane
tmux send-keys -t "$SESSION" "true" Enter
sleep 1
capture() {  # name, spy arguments, seconds to let it run
  tmux send-keys -t "$SESSION" "clear; $BIN/magfloor-spy $2" Enter
  sleep "$3"
  tmux capture-pane -p -t "$SESSION" | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}' > "$OUT/$1.txt"
  echo "wrote $OUT/$1.txt"
}
capture topics-verbose "topics verbose" 10
capture show-pose "show mf/pose" 6
capture health "health" 10
capture participants "participants" 4
