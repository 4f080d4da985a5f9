#!/usr/bin/env bash
# `make setup-ros`: Debian's ROS 1 (roscore, rospy, rosbag, actionlib, genmsg, the message packages) made importable
# in .venv.
# Installs with apt-get when run as root and the packages are missing; otherwise says what it could not do.
# It never fails the setup: without ROS the ROS tests skip with the reason (CI=true makes them fail instead).
set -uo pipefail
VENV=${1:-.venv}
PACKAGES="ros-core python3-rospy python3-rosbag python3-genpy python3-genmsg python3-actionlib python3-std-msgs python3-geometry-msgs python3-nav-msgs python3-visualization-msgs python3-rosgraph-msgs python3-tf2-msgs"
DIST=/usr/lib/python3/dist-packages
PTH_NAME=zz-debian-ros.pth  # zz: read after the venv's own .pth files; the line is appended to sys.path, so venv packages win

have_ros() { command -v roscore >/dev/null 2>&1 && [ -d "$DIST/rospy" ] && [ -d "$DIST/rosbag" ] && [ -d "$DIST/visualization_msgs" ] && [ -d "$DIST/actionlib" ] && [ -d "$DIST/genmsg" ] && [ -d "$DIST/tf2_msgs" ]; }

if have_ros; then
    echo "setup-ros: ROS 1 already installed (roscore $(command -v roscore))"
elif [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "setup-ros: installing Debian ROS 1 packages: $PACKAGES"
    export DEBIAN_FRONTEND=noninteractive
    if ! apt-get install -y -q $PACKAGES >/tmp/mmf-setup-ros.log 2>&1; then
        apt-get update -q >>/tmp/mmf-setup-ros.log 2>&1
        apt-get install -y -q $PACKAGES >>/tmp/mmf-setup-ros.log 2>&1 || echo "setup-ros: apt-get install failed (see /tmp/mmf-setup-ros.log); ROS tests will skip"
    fi
else
    echo "setup-ros: ROS 1 is not installed and this is not a root Debian shell; run as root:"
    echo "  apt-get install -y $PACKAGES"
    echo "setup-ros: ROS tests will skip (CI=true makes them fail)"
fi

SITE=$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
if have_ros; then
    echo "$DIST" > "$SITE/$PTH_NAME"
    if "$VENV/bin/python" -c 'import rospy, rosbag, genpy, genmsg, actionlib, nav_msgs.msg, visualization_msgs.msg, tf2_msgs.msg' 2>/dev/null; then
        echo "setup-ros: $SITE/$PTH_NAME puts $DIST after the venv's packages; rospy imports in $VENV"
    else
        echo "setup-ros: $DIST is on the venv's path but rospy does not import there; ROS tests will skip"
    fi
else
    rm -f "$SITE/$PTH_NAME"
fi
exit 0
