#!/usr/bin/env bash
# A real RViz showing the Zeno vehicle side's markers, captured to a PNG (docs/ros.md, RViz; docs/rviz.png).
# Starts, on a free loopback port and a virtual display, roscore, `mmf vehicle zeno_ros --ros`, a few missions
# with `mmf send zeno_ros --ros`, then `rviz -d tools/zeno.rviz`; captures the screen and stops what it started.
# Needs `make setup-ros` and, as root: apt-get install rviz xvfb imagemagick.
#     bash tools/rviz-snapshot.sh [OUT.png]
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=$(realpath -m "${1:-docs/rviz.png}")
MMF=(.venv/bin/python -m mmframework)
WORK=$(mktemp -d /tmp/mmf-rviz.XXXXXX)
PORT=$(.venv/bin/python -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$PORT ROS_HOME=$WORK ROS_IP=127.0.0.1 DISPLAY=:$((PORT % 1000 + 100))
PIDS=()
# Stopped last first (RViz before its display, the vehicle before its master), by process group.
cleanup() { local i; for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do kill -INT -- "-${PIDS[i]}" 2>/dev/null || true
                sleep 1; done
            for pid in "${PIDS[@]}"; do kill -KILL -- "-$pid" 2>/dev/null || true; done; }
trap cleanup EXIT
start() { local log=$1; shift; setsid "$@" >"$WORK/$log" 2>&1 & PIDS+=($!); }
wait_for() { for _ in $(seq 120); do grep -q "$2" "$WORK/$1" 2>/dev/null && return 0; sleep 0.5; done
             echo "rviz-snapshot: '$2' never appeared in $WORK/$1" >&2; exit 1; }

start roscore.log roscore -p "$PORT"
wait_for roscore.log "started core service"
start vehicle.log "${MMF[@]}" vehicle zeno_ros --ros --speed 0
wait_for vehicle.log "serving on"
# The gate, the buoy map (plan A fails, plan B finds the buoys), the moves around them and a survey: every kind
# of marker the vehicle side draws.
"${MMF[@]}" send zeno_ros --ros --keep-going "cross gate" "map buoy area A" "map buoy area B" "make move A" \
    "NE quadrant survey" >"$WORK/send.log" 2>&1 || true
start xvfb.log Xvfb "$DISPLAY" -screen 0 1280x800x24
sleep 2
start rviz.log env LIBGL_ALWAYS_SOFTWARE=1 rviz -d tools/zeno.rviz
sleep 20
import -display "$DISPLAY" -window root "$OUT"
echo "wrote $OUT (logs in $WORK)"
