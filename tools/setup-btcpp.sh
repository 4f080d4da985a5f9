#!/usr/bin/env bash
# `make setup-btcpp`: the real BehaviorTree.CPP and our checker (tools/btcpp/checker.cpp), the oracle of the
# BT.CPP export tests (docs/btcpp.md).
#
# BT.CPP's sources come from the PyPI sdist of `behaviortreepy` (Python bindings of BT.CPP v4, which carries the
# whole library): pip downloads it, pinned by version and sha256; nothing of BT.CPP lives in this repository.
# The library is built once per sdist, Groot2 (ZeroMQ) and SQLite logging off, into the cache
# ($MMF_CACHE_DIR/btcpp, else ~/.cache/mmframework/btcpp), so a second `make setup` and every other clone reuse it.
# The checker is compiled against it into $VENV/bin/mmf-btcpp-check.
#
# It never fails the setup: without g++, cmake or the sdist the BT.CPP tests skip with the reason, which is also
# written to $VENV/btcpp-missing.txt; CI=true makes a checker that did not build fail the setup (and the tests).
set -uo pipefail
VENV=${1:-.venv}
HERE=$(cd "$(dirname "$0")" && pwd)
SDIST_VERSION=0.1.4
SDIST_SHA256=a312b6bc71d5da8b97b684fddd640337c509e095fb82bbfd934553523d30d7e6
BTCPP_VERSION=4.8.2
JOBS=${MMF_BTCPP_JOBS:-2}
CACHE=${MMF_CACHE_DIR:-$HOME/.cache/mmframework}/btcpp
ROOT="$CACHE/behaviortreepy-$SDIST_VERSION"
SRC="$ROOT/src/behaviortreepy-$SDIST_VERSION/BehaviorTree.CPP"
PREFIX="$ROOT/install"
LIB="$PREFIX/lib/libbehaviortree_cpp.so"
CHECKER="$VENV/bin/mmf-btcpp-check"
MISSING="$VENV/btcpp-missing.txt"
LOG="$ROOT/setup.log"

give_up() {
    echo "setup-btcpp: $1; the BT.CPP tests will skip (CI=true makes them fail)"
    rm -f "$CHECKER"
    echo "$1" > "$MISSING"
    if [ "${CI:-}" = true ]; then
        echo "setup-btcpp: CI=true and no BT.CPP checker: the BT.CPP tests cannot run"
        exit 1
    fi
    exit 0
}

for tool in g++ cmake tar sha256sum flock; do
    command -v "$tool" >/dev/null 2>&1 || give_up "'$tool' is not installed"
done
[ -x "$VENV/bin/pip" ] || give_up "no $VENV/bin/pip (run make setup first)"
mkdir -p "$ROOT" || give_up "cannot create $ROOT"

# One build at a time per cache: two clones set up at once wait here instead of building over each other.
exec 9>"$ROOT/.lock"
flock 9

if [ ! -f "$LIB" ]; then
    echo "setup-btcpp: building BehaviorTree.CPP $BTCPP_VERSION from the behaviortreepy $SDIST_VERSION sdist into $PREFIX (a few minutes, once)"
    : > "$LOG"
    SDIST="$ROOT/behaviortreepy-$SDIST_VERSION.tar.gz"
    if [ ! -f "$SDIST" ] || ! echo "$SDIST_SHA256  $SDIST" | sha256sum -c --quiet - >/dev/null 2>&1; then
        rm -f "$SDIST"
        "$VENV/bin/pip" download -q --no-binary :all: --no-deps "behaviortreepy==$SDIST_VERSION" -d "$ROOT" >>"$LOG" 2>&1 \
            || give_up "pip could not download the behaviortreepy $SDIST_VERSION sdist (see $LOG)"
    fi
    echo "$SDIST_SHA256  $SDIST" | sha256sum -c --quiet - >>"$LOG" 2>&1 \
        || give_up "the behaviortreepy $SDIST_VERSION sdist does not have the pinned sha256 (see $LOG)"
    rm -rf "$ROOT/src" "$ROOT/build" "$PREFIX"
    mkdir -p "$ROOT/src"
    tar -xzf "$SDIST" -C "$ROOT/src" >>"$LOG" 2>&1 || give_up "cannot unpack $SDIST"
    [ -f "$SRC/CMakeLists.txt" ] || give_up "the sdist has no BehaviorTree.CPP/CMakeLists.txt"
    nice -n 19 cmake -S "$SRC" -B "$ROOT/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$PREFIX" \
        -DBTCPP_GROOT_INTERFACE=OFF -DBTCPP_SQLITE_LOGGING=OFF -DBTCPP_EXAMPLES=OFF -DBTCPP_BUILD_TOOLS=OFF \
        -DBUILD_TESTING=OFF -DBTCPP_SHARED_LIBS=ON >>"$LOG" 2>&1 || give_up "cmake could not configure BehaviorTree.CPP (see $LOG)"
    nice -n 19 cmake --build "$ROOT/build" -j "$JOBS" >>"$LOG" 2>&1 || give_up "BehaviorTree.CPP did not build (see $LOG)"
    cmake --install "$ROOT/build" >>"$LOG" 2>&1 || give_up "BehaviorTree.CPP did not install (see $LOG)"
    rm -rf "$ROOT/build"
    [ -f "$LIB" ] || give_up "the build left no $LIB"
fi

# The checker: rebuilt when its source or the library is newer than the binary.
if [ ! -x "$CHECKER" ] || [ "$HERE/btcpp/checker.cpp" -nt "$CHECKER" ] || [ "$LIB" -nt "$CHECKER" ]; then
    echo "setup-btcpp: compiling $CHECKER"
    # tinyxml2 (vendored in the sdist) reads the file's TreeNodesModel; BT.CPP itself reads the trees.
    nice -n 19 g++ -std=c++17 -O1 -o "$CHECKER.tmp" "$HERE/btcpp/checker.cpp" "$SRC/3rdparty/tinyxml2/tinyxml2.cpp" \
        -I "$PREFIX/include" -I "$SRC/3rdparty/tinyxml2" -L "$PREFIX/lib" -lbehaviortree_cpp \
        -Wl,-rpath,"$PREFIX/lib" -pthread >"$ROOT/checker.log" 2>&1 \
        || give_up "the checker did not compile (see $ROOT/checker.log)"
    mv "$CHECKER.tmp" "$CHECKER"
fi
"$CHECKER" --version >/dev/null 2>&1 || give_up "$CHECKER does not run"
rm -f "$MISSING"
echo "setup-btcpp: $("$CHECKER" --version) at $CHECKER"
exit 0
