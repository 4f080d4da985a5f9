"""The console's gate: the token on every request, same-origin WebSockets, one controller, bounded input.

A real console (uvicorn on a free loopback port, a real manager over Zeno's world) and real clients (httpx,
the websockets library).
"""

from __future__ import annotations

import json
from typing import Any

import httpx
import pytest
from websockets.exceptions import ConnectionClosed, InvalidStatus
from websockets.sync.client import ClientConnection, connect

from mmframework.web.app import MAX_MESSAGE, MESSAGE_BURST, cookie_name
from mmframework.web.console import MAX_TEXT
from mmframework.web.server import WS_MAX_SIZE

from .conftest import Running, ServeFactory


def ws_url(running: Running, token: str | None) -> str:
    base = running.base.replace("http://", "ws://") + "/ws"
    return base if token is None else f"{base}?token={token}"


def open_socket(running: Running, token: str | None, origin: str | None = "same") -> ClientConnection:
    host = running.base.split("//", 1)[1]
    chosen = f"http://{host}" if origin == "same" else origin
    return connect(ws_url(running, token), origin=chosen, open_timeout=10)  # type: ignore[arg-type]


def receive(socket: ClientConnection, kind: str) -> dict[str, Any]:
    """The next message of ``kind`` (others are skipped)."""
    while True:
        message: dict[str, Any] = json.loads(socket.recv(timeout=30))
        if message["type"] == kind:
            return message


@pytest.mark.parametrize("path", ["/", "/api/state", "/api/scene", "/static/console.js", "/nowhere"])
@pytest.mark.parametrize("token", [None, "wrong-token"])
def test_http_without_the_token_is_refused(serve: ServeFactory, path: str, token: str | None) -> None:
    running = serve()
    params = {} if token is None else {"token": token}
    response = httpx.get(running.base + path, params=params)
    assert response.status_code == 401
    assert "token" in response.text and "<" not in response.text


def test_the_token_opens_the_page_which_sets_its_cookie_for_the_api(serve: ServeFactory) -> None:
    running = serve()
    page = httpx.get(running.url)
    assert page.status_code == 200 and "<title>mmf console</title>" in page.text
    assert "default-src 'none'" in page.headers["content-security-policy"]
    port = int(running.base.rsplit(":", 1)[1])
    cookie = page.cookies[cookie_name(port)]
    state = httpx.get(running.base + "/api/state", cookies={cookie_name(port): cookie})
    assert state.status_code == 200 and state.json()["state"]["vehicle"] == "zeno_ros"
    bearer = httpx.get(running.base + "/api/scene", headers={"Authorization": f"Bearer {running.console.token}"})
    assert bearer.status_code == 200 and bearer.json()["bounds"] is not None


@pytest.mark.parametrize(
    ("token", "origin"),
    [(None, "same"), ("wrong-token", "same"), ("valid", "http://evil.example"), ("valid", None)],
    ids=["no-token", "wrong-token", "cross-origin", "no-origin"],
)
def test_websocket_without_token_or_from_another_origin_is_refused(
    serve: ServeFactory, token: str | None, origin: str | None
) -> None:
    running = serve()
    chosen = running.console.token if token == "valid" else token
    with pytest.raises(InvalidStatus) as refused:
        open_socket(running, chosen, origin)
    assert refused.value.response.status_code == 403


def test_the_controller_commands_a_watcher_is_refused_until_it_takes_control(serve: ServeFactory) -> None:
    running = serve()
    with open_socket(running, running.console.token) as first, open_socket(running, running.console.token) as second:
        hello_first, hello_second = receive(first, "hello"), receive(second, "hello")
        assert hello_first["controller"] == hello_first["client"] == hello_second["controller"]
        second.send(json.dumps({"type": "command", "text": "go to the goal and cross the gate"}))
        assert "you are watching" in receive(second, "error")["text"]
        second.send(json.dumps({"type": "take_control"}))
        while receive(first, "control")["controller"] != hello_second["client"]:
            pass  # its own grant at connect came first
        first.send(json.dumps({"type": "answer", "text": "yes"}))
        assert "you are watching" in receive(first, "error")["text"]
    assert running.manager.completed == []  # nothing a watcher sent reached the manager


def test_oversized_commands_and_messages_are_refused(serve: ServeFactory) -> None:
    running = serve()
    with open_socket(running, running.console.token) as socket:
        receive(socket, "hello")
        socket.send(json.dumps({"type": "command", "text": "x" * (MAX_TEXT + 1)}))
        assert f"at most {MAX_TEXT}" in receive(socket, "error")["text"]
        socket.send(json.dumps({"type": "command", "text": "y" * MAX_MESSAGE}))
        assert f"at most {MAX_MESSAGE}" in receive(socket, "error")["text"]
        socket.send("{not json")
        assert "not JSON" in receive(socket, "error")["text"]
    with open_socket(running, running.console.token) as socket:
        receive(socket, "hello")
        socket.send("z" * (WS_MAX_SIZE + 1))  # past uvicorn's frame limit: the server closes the socket (1009)
        with pytest.raises(ConnectionClosed) as closed:
            while True:
                socket.recv(timeout=10)
        assert closed.value.rcvd is not None and closed.value.rcvd.code == 1009
    logged = (running.session_dir / "session.jsonl").read_text(encoding="utf-8")
    assert running.manager.completed == [] and '"command"' not in logged


def test_a_burst_of_messages_is_rate_limited(serve: ServeFactory) -> None:
    running = serve()
    with open_socket(running, running.console.token) as socket:
        receive(socket, "hello")
        for _ in range(MESSAGE_BURST + 5):
            socket.send(json.dumps({"type": "nonsense"}))
        errors = [receive(socket, "error")["text"] for _ in range(MESSAGE_BURST + 5)]
    assert sum("too many messages" in e for e in errors) >= 4
    assert sum("unknown type" in e for e in errors) <= MESSAGE_BURST + 1


def test_stop_while_the_manager_asks_answers_the_question_and_nothing_runs(serve: ServeFactory) -> None:
    running = serve()
    with open_socket(running, running.console.token) as socket:
        receive(socket, "hello")
        socket.send(json.dumps({"type": "command", "text": "go to the goal and cross the gate"}))
        while receive(socket, "question")["question"] is None:
            pass
        socket.send(json.dumps({"type": "command", "text": "stop"}))
        assert receive(socket, "outcome")["status"] == "rephrase"  # every later question got the stop too
        assert receive(socket, "outcome")["status"] == "stopped"  # then the stop command itself
    kinds = [e["kind"] for e in running.console.hub.history]
    assert "task_start" not in kinds and kinds[-2:] == ["command", "stop"]
    clarify = [e for e in running.console.hub.history if e["kind"] == "clarify"]
    assert clarify and all(e["answer"] == "stop" for e in clarify)
