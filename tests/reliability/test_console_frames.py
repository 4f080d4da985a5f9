"""The console's socket and manager thread against every malformed frame: a reply each time, never a dropped socket.

A real console (uvicorn on a free loopback port) over a real manager: RAMI's trained model (the surrogate that
once killed the manager thread in its tokenizer), or Zeno's world planned by the real ``ModelPlanner`` over the
torch-free lookup model. Real clients: the websockets library and httpx.
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx
import pytest
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import ClientConnection, connect

from mmframework.manager.manager import MissionManager
from mmframework.manager.session import open_manager
from mmframework.manager.session_log import read_session_log
from mmframework.planning import ModelPlanner
from mmframework.plugins import PluginHost, make_host
from mmframework.testing.lookup import LookupPlanner
from mmframework.web.app import MAX_MESSAGE
from mmframework.web.server import WS_MAX_SIZE, Console, open_console

RAMI_COMMAND = "receive the waypoint and move to it"
ZENO_COMMAND = "go to the goal and cross the gate"
PACE_S = 0.6  # the rate limit refills 2 messages a second: paced frames each get their own answer

# Every malformed frame of issue 36 and its neighbours, and the words of the reply each must get.
FRAMES: list[tuple[str, str | bytes, str]] = [
    ("binary", b"\x00\x01binary", "message refused: a binary frame"),
    ("empty_binary", b"", "message refused: a binary frame"),
    ("deeply_nested", "[" * 2000 + "]" * 2000, "message refused: nested too deeply"),
    ("nested_mixed", "[" * 1900 + '{"a": 1}' + "]" * 1900, "message refused: nested too deeply"),
    # 1,500 nested objects take 9,001 characters: over the size cap, which answers before any parsing
    ("nested_object", '{"a":' * 1500 + "1" + "}" * 1500, f"message refused: 9001 characters, at most {MAX_MESSAGE}"),
    ("oversized", "x" * 20_000, f"at most {MAX_MESSAGE}"),
    ("oversized_json", json.dumps({"type": "command", "text": "go " * 100_000}), f"at most {MAX_MESSAGE}"),
    ("invalid_json", "{not json", "message refused: not JSON"),
    ("empty_text", "", "message refused: not JSON"),
    ("truncated_json", '{"type": "command", "text": "go', "message refused: not JSON"),
    ("json_array", "[1, 2]", "message refused: not a JSON object"),
    ("json_string", '"go"', "message refused: not a JSON object"),
    ("unknown_type", '{"type": {"nested": [1]}}', "message refused: unknown type"),
    ("lone_surrogate", '{"type": "command", "text": "\\ud800 go"}', "not valid Unicode: a lone surrogate U+D800"),
    ("escape_sequence", '{"type": "command", "text": "go \\u001b[2J"}', "control character U+001B"),
    ("nul", '{"type": "command", "text": "go\\u0000"}', "control character U+0000"),
    ("number_text", '{"type": "command", "text": 42}', "must be text"),
    ("nested_text", '{"type": "command", "text": {"a": ["b"]}}', "must be text"),
    ("long_command", json.dumps({"type": "command", "text": "x" * 600}), "at most 500"),
    ("blank_command", '{"type": "command", "text": "   "}', "is empty"),
    ("stray_answer", '{"type": "answer", "text": "yes"}', "no question is waiting"),
    ("surrogate_answer", '{"type": "answer", "text": "\\udfff"}', "not valid Unicode"),
]


@dataclass
class Live:
    """A console serving on a background thread."""

    console: Console
    manager: MissionManager
    session_dir: Path
    thread: threading.Thread

    @property
    def base(self) -> str:
        return self.console.url.split("/?", 1)[0]

    def socket(self) -> ClientConnection:
        host = self.base.split("//", 1)[1]
        url = f"ws://{host}/ws?token={self.console.token}"
        return connect(url, origin=f"http://{host}", open_timeout=10, max_size=None)  # type: ignore[arg-type]

    def get_state(self) -> httpx.Response:
        return httpx.get(self.base + "/api/state", headers={"Authorization": f"Bearer {self.console.token}"})


Start = Callable[..., Live]


@pytest.fixture
def start(tmp_path: Path) -> Iterator[Start]:
    """``start(vehicle, host=..., planner=...)`` -> a running console; each is stopped at the end of the test."""
    started: list[Live] = []

    def factory(vehicle: str, *, host: PluginHost | None = None, planner: Any = None, score: bool = True) -> Live:
        host = host or make_host()
        folder = tmp_path / f"session-{len(started)}"
        manager = open_manager(host, vehicle, session_dir=folder, planner=planner, score=score)
        console = open_console(manager, host, [], port=0)
        live = Live(console, manager, folder, console.start_in_thread())
        started.append(live)
        return live

    yield factory
    for live in started:
        live.console.stop()
        live.thread.join(10)
        live.manager.close()


def receive(socket: ClientConnection, kind: str) -> dict[str, Any]:
    """The next message of ``kind`` (others are skipped)."""
    while True:
        message: dict[str, Any] = json.loads(socket.recv(timeout=120))
        if message["type"] == kind:
            return message


def until_outcome(socket: ClientConnection) -> str:
    """The status of the command under way; whatever this small model asks (a confirmation) is answered no."""
    while True:
        message: dict[str, Any] = json.loads(socket.recv(timeout=120))
        if message["type"] == "question" and message["question"] is not None:
            socket.send(json.dumps({"type": "answer", "text": "no"}))
        elif message["type"] == "outcome":
            return str(message["status"])


def zeno_planner(host: PluginHost) -> ModelPlanner:
    """The real planner over a lookup model that plans every command (and paraphrase) alike: nothing is asked."""
    spec = host.load_vehicle("zeno_ros")
    plan = "go to received goal, cross gate"
    return ModelPlanner(host.vehicle_for(spec), LookupPlanner(plans={ZENO_COMMAND: plan}, default_plan=plan))


def send_all_malformed(socket: ClientConnection) -> list[str]:
    """Send every frame of ``FRAMES``; the reply each got (the socket must answer all of them)."""
    replies = []
    for _, frame, _ in FRAMES:
        socket.send(frame)
        replies.append(receive(socket, "error")["text"])
        time.sleep(PACE_S)
    return replies


def test_every_malformed_frame_gets_a_reply_and_the_next_command_runs_on_the_trained_model(
    start: Start, rami_cache: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("MMF_CACHE_DIR", str(rami_cache))
    live = start("rami_poc", score=False)  # the trained model and its novelty index, as `mmf serve` loads them
    with live.socket() as socket:
        receive(socket, "hello")
        replies = send_all_malformed(socket)
        for (name, _, expected), reply in zip(FRAMES, replies, strict=True):
            assert expected in reply, (name, reply)
        assert live.get_state().status_code == 200  # the state is served throughout
        socket.send(json.dumps({"type": "command", "text": RAMI_COMMAND}))
        status = until_outcome(socket)
    assert status in {"done", "failed", "skipped", "stopped", "rephrase"}
    assert live.thread.is_alive() and live.console.session._thread.is_alive()
    commands = [e["text"] for e in read_session_log(live.session_dir / "session.jsonl") if e["kind"] == "command"]
    assert commands == [RAMI_COMMAND]  # nothing malformed reached the manager
    assert [e["kind"] for e in live.get_state().json()["history"]].count("plan") >= 1


@pytest.mark.parametrize(
    ("name", "frame", "code"),
    [
        ("invalid_utf8_text_frame", b"go \xff\xfe there", 1007),  # RFC 6455: the connection fails, with a close frame
        ("over_the_frame_limit", "y" * (WS_MAX_SIZE + 1), 1009),
    ],
)
def test_frames_the_protocol_refuses_close_with_a_code_and_the_console_goes_on(
    start: Start, name: str, frame: str | bytes, code: int
) -> None:
    live = start("zeno_ros", planner=zeno_planner(make_host()))
    with live.socket() as socket:
        receive(socket, "hello")
        if isinstance(frame, bytes):
            socket.send(frame, text=True)  # bytes in a text frame: the client does not check them, the server does
        else:
            socket.send(frame)
        with pytest.raises(ConnectionClosed) as closed:
            while True:
                socket.recv(timeout=30)
    assert closed.value.rcvd is not None and closed.value.rcvd.code == code  # a close frame, not a silent drop
    with live.socket() as socket:  # a new socket gets the session and commands the vehicle
        receive(socket, "hello")
        socket.send(json.dumps({"type": "command", "text": ZENO_COMMAND}))
        assert receive(socket, "outcome")["status"] == "done"


OBSERVER_PLUGIN = """
import mmframework


@mmframework.hookimpl
def mmf_observe_manager_event(event):
    if event.kind == "command" and event.data.get("text") == "trip the observer":
        raise ZeroDivisionError("a plugin's bug")
"""


def test_a_failure_inside_the_manager_thread_is_reported_and_the_next_command_runs(
    start: Start, tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    plugins = tmp_path / "plugins"
    plugins.mkdir()
    (plugins / "buggy_observer.py").write_text(OBSERVER_PLUGIN, encoding="utf-8")
    host = make_host(plugins)
    live = start("zeno_ros", host=host, planner=zeno_planner(host))
    with live.socket() as socket:
        receive(socket, "hello")
        socket.send(json.dumps({"type": "command", "text": "trip the observer"}))
        error = receive(socket, "error")["text"]
        assert error.startswith("ZeroDivisionError: a plugin's bug (an unexpected failure")
        socket.send(json.dumps({"type": "command", "text": ZENO_COMMAND}))
        assert receive(socket, "outcome")["status"] == "done"
    state = live.get_state()
    assert state.status_code == 200
    [shown] = [e for e in state.json()["history"] if e["kind"] == "error"]  # the page gets the error, not the trace
    assert shown["command"] == "trip the observer" and "traceback" not in shown
    logged = read_session_log(live.session_dir / "session.jsonl")
    [failure] = [e for e in logged if e["kind"] == "error"]
    assert failure["command"] == "trip the observer" and "ZeroDivisionError" in failure["traceback"]
    results = [(e["tag"], e["status"]) for e in logged if e["kind"] == "task_result"]
    assert results == [("go to received goal", "SUCCESS"), ("cross gate", "SUCCESS")]
    [line] = [r for r in caplog.records if r.name == "mmframework.web"]  # the console's log: one line, no trace
    assert line.getMessage().startswith("the manager failed on 'trip the observer': ZeroDivisionError")
    assert line.levelname == "ERROR" and line.exc_info is None


def test_a_resumed_session_log_with_a_lone_surrogate_does_not_break_the_state_api(start: Start) -> None:
    # A log written before text was checked at the door: /api/state answers with ASCII JSON, not a 500.
    host = make_host()
    live = start("zeno_ros", host=host, planner=zeno_planner(host))
    live.console.hub.history.append({"kind": "command", "text": "\ud800 go"})
    response = live.get_state()
    assert response.status_code == 200 and response.json()["history"][-1]["text"] == "\ud800 go"


ERROR_OBSERVER_PLUGIN = """
import mmframework


@mmframework.hookimpl
def mmf_observe_manager_event(event):
    if event.kind == "error":
        raise RuntimeError("the observer fails on the error too")
"""


def test_a_failure_that_recurs_while_it_is_recorded_still_reaches_the_log_and_the_page_once(tmp_path: Path) -> None:
    # The disk refuses the state and a plugin's observer fails on the error event itself: neither may hide the
    # first failure, and the session log holds it once.
    plugins = tmp_path / "plugins"
    plugins.mkdir()
    (plugins / "failing_observer.py").write_text(ERROR_OBSERVER_PLUGIN, encoding="utf-8")
    host = make_host(plugins)
    shown: list[dict[str, Any]] = []
    with open_manager(host, "zeno_ros", session_dir=tmp_path / "session", planner=zeno_planner(host)) as manager:
        manager.on_event = lambda event: shown.append(event.to_dict())
        (tmp_path / "not_a_folder").write_text("a file where the state's folder should be", encoding="utf-8")
        manager.state_path = tmp_path / "not_a_folder" / "state.json"
        text = manager.record_failure("cross the gate", KeyError("no such buoy"))
    assert text.startswith("KeyError: 'no such buoy' (an unexpected failure")
    logged = [e for e in read_session_log(tmp_path / "session" / "session.jsonl") if e["kind"] == "error"]
    assert len(logged) == 1 and logged[0]["text"] == text and "KeyError" in logged[0]["traceback"]
    assert [e["text"] for e in shown if e["kind"] == "error"] == [text]  # the page's observer got it after the fail
