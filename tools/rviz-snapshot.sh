#!/usr/bin/env bash
# A real RViz showing the Zeno vehicle side's markers, captured to a PNG (docs/ros.md, RViz; docs/rviz.png).
# Starts, on a free loopback port and a virtual display, roscore, `mmf vehicle zeno_ros --ros`, a few missions
# with `mmf send zeno_ros --ros`, then `rviz -d tools/zeno.rviz`; captures the screen and stops what it started.
# The Displays panel (Global Status expanded) is also cut out to OUT-status.png, and the script fails when any
# status in it is a warning or an error (tools/rviz_status.py).
# Needs `make setup-ros` and, as root: apt-get install rviz xvfb imagemagick.
#     bash tools/rviz-snapshot.sh [OUT.png]       (RVIZ_CONFIG=FILE.rviz: another view)
set -euo pipefail
OUT=$(realpath -m "${1:-$(dirname "$0")/../docs/rviz.png}")  # before the cd: a relative OUT is the caller's
cd "$(dirname "$0")/.."
MMF=(.venv/bin/python -m mmframework)
WORK=$(mktemp -d /tmp/mmf-rviz.XXXXXX)
PORT=$(.venv/bin/python -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$PORT ROS_HOME=$WORK ROS_IP=127.0.0.1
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
# The gate, the buoy map (plan A fails as the world scripts it, plan B finds the buoys), the moves around them and
# a survey: every kind of marker the vehicle side draws. mmf send exits 1 for plan A's failure, so the last
# mission's success is what is checked.
"${MMF[@]}" send zeno_ros --ros --keep-going "cross gate" "map buoy area A" "map buoy area B" "make move A" \
    "NE quadrant survey" >"$WORK/send.log" 2>&1 || true
grep -q "memory completed_missions: .*NE quadrant survey" "$WORK/send.log" \
    || { echo "rviz-snapshot: the missions did not run (see $WORK/send.log)" >&2; exit 1; }
# Xvfb picks a free display and writes its number to the file descriptor given.
start xvfb.log bash -c "exec Xvfb -displayfd 3 -screen 0 1280x800x24 3>'$WORK/display'"
wait_for display "[0-9]"
export DISPLAY=":$(head -1 "$WORK/display")"
start rviz.log env LIBGL_ALWAYS_SOFTWARE=1 rviz -d "${RVIZ_CONFIG:-tools/zeno.rviz}"
wait_for rviz.log "OpenGl version"
STATUS="${OUT%.png}-status.png"
capture() { import -display "$DISPLAY" -window root "$OUT"
            # The Displays panel of a 1280x800 RViz 1.14 window: below the tool bar, left of the view's splitter.
            convert "$OUT" -crop 342x260+0+63 +repage "$STATUS"; }
# RViz paints its window a while after it starts (longer on a loaded machine): capture until the panel is there,
# then again once the latched markers and the transforms have had time to arrive.
for try in $(seq 90); do
    capture
    .venv/bin/python tools/rviz_status.py --drawn "$STATUS" >/dev/null && break
    [ "$try" = 90 ] && { echo "rviz-snapshot: RViz never drew its window (see $WORK/rviz.log)" >&2; exit 1; }
    sleep 2
done
sleep 10
capture
echo "wrote $OUT and $STATUS (logs in $WORK)"
.venv/bin/python tools/rviz_status.py "$STATUS"
