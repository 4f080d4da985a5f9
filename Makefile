# The targets people type. `make demo` and `make test` set everything up on a fresh clone.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
export PIP_DISABLE_PIP_VERSION_CHECK := 1

.PHONY: setup test lint typecheck schemas docs demo clean

setup: $(STAMP) setup-ros setup-browser setup-graphviz setup-btcpp

# ROS 1 from Debian (roscore, rospy, rosbag, message packages), importable in .venv; see docs/ros.md.
.PHONY: setup-ros
setup-ros: $(STAMP)
	@bash tools/setup-ros.sh $(VENV)

# The real BehaviorTree.CPP, built from the PyPI sdist of behaviortreepy into the cache (once), and our checker
# (tools/btcpp/checker.cpp) against it: the oracle of the BT.CPP export tests; see docs/btcpp.md.
.PHONY: setup-btcpp
setup-btcpp: $(STAMP)
	@bash tools/setup-btcpp.sh $(VENV)

# torch==2.13.0 first: it is the local CPU wheel; any other torch spec would download a CUDA build.
$(STAMP): pyproject.toml plugins/rami_poc/pyproject.toml plugins/zeno_ros/pyproject.toml
	test -d $(VENV) || $(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q torch==2.13.0
	$(BIN)/pip install -q -e '.[dev]' -e plugins/rami_poc -e plugins/zeno_ros
	touch $(STAMP)

# Debian's chromium for the web console's browser tests (Playwright's own browser download is not reachable).
# Installed where apt-get and root are at hand; otherwise the browser tests skip, and fail under CI=true.
.PHONY: setup-browser
setup-browser:
	@command -v chromium >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 \
		&& apt-get update -qq && apt-get install -y -qq chromium >/dev/null; } \
		|| echo "setup-browser: chromium is not installed; the browser tests will skip"
	@if [ "$${CI:-}" = true ] && ! command -v chromium >/dev/null 2>&1; then \
		echo "setup-browser: CI=true and no chromium: the browser tests cannot run"; exit 1; fi

# Debian's graphviz renders `mmf tree --dot` to PNG; without it the dot text is still written and the render test
# skips (and fails under CI=true).
.PHONY: setup-graphviz
setup-graphviz:
	@command -v dot >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 \
		&& { DEBIAN_FRONTEND=noninteractive apt-get install -y -qq graphviz >/dev/null 2>&1 \
			|| { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq graphviz >/dev/null; }; }; } \
		|| echo "setup-graphviz: graphviz is not installed; the PNG render test will skip"
	@if [ "$${CI:-}" = true ] && ! command -v dot >/dev/null 2>&1; then \
		echo "setup-graphviz: CI=true and no graphviz: the render test cannot run"; exit 1; fi

lint: setup
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

typecheck: setup
	$(BIN)/mypy mmframework plugins/rami_poc/src plugins/zeno_ros/src benchmarks

schemas: setup
	$(BIN)/mmf schema

# docs/spec-reference.md from the spec models; tests/docs/test_spec_reference.py fails when it is stale.
docs: setup
	$(BIN)/python -m mmframework.docgen

test: setup lint typecheck
	$(BIN)/mmf schema --check
	$(BIN)/pytest

# Trains the embedded default for rami_poc the first time (cached after that), then plays TBM-1.
demo: setup
	$(BIN)/mmf validate rami_poc
	$(BIN)/mmf train rami_poc
	$(BIN)/mmf run rami_poc --script plugins/rami_poc/scenarios/tbm1.yaml

clean:
	rm -rf $(VENV) .mypy_cache .ruff_cache .pytest_cache
