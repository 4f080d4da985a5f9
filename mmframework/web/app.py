"""The console's ASGI app (Starlette): the page, a small JSON API and one WebSocket per browser.

Every HTTP and WebSocket request must carry the access token (``?token=``, an ``Authorization: Bearer``
header, or the cookie the page sets); without it the answer is 401, or 403 for a WebSocket. A WebSocket must
also come from the page's own origin. Only the browser in control may send commands and answers; the others
watch until one takes control explicitly. Messages are bounded in size and rate.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import secrets
from collections.abc import AsyncIterator, Awaitable, Callable, MutableMapping
from importlib.resources import files
from typing import Any

from starlette.applications import Starlette
from starlette.requests import HTTPConnection, Request
from starlette.responses import PlainTextResponse, Response
from starlette.routing import Route, WebSocketRoute
from starlette.websockets import WebSocket, WebSocketDisconnect

from mmframework.errors import quote, shorten

from .console import ConsoleError, ConsoleSession
from .hub import Client, ConsoleHub, RateLimit

Scope = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[MutableMapping[str, Any]]]
Send = Callable[[MutableMapping[str, Any]], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

_LOG = logging.getLogger("mmframework.web")

MAX_MESSAGE = 4096
"""Longest WebSocket message from a browser, in characters; a longer one (up to uvicorn's frame limit,
``server.WS_MAX_SIZE``) is refused with a reply and the socket stays open."""
MESSAGES_PER_SECOND = 2.0
MESSAGE_BURST = 10
STATIC = {
    "console.js": "text/javascript",
    "scene.js": "text/javascript",
    "console.css": "text/css",
}
_SECURITY_HEADERS = {
    "Content-Security-Policy": (
        "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; connect-src 'self'; "
        "frame-ancestors 'none'; base-uri 'none'; form-action 'none'"
    ),
    "X-Content-Type-Options": "nosniff",
    "Referrer-Policy": "no-referrer",
    "Cache-Control": "no-store",
}


def new_token() -> str:
    """A random access token (32 bytes, URL-safe)."""
    return secrets.token_urlsafe(32)


def cookie_name(port: int) -> str:
    # Cookies ignore ports: two consoles on one machine keep their own token.
    return f"mmf_console_{port}"


class TokenGate:
    """Refuses every request without the token (HTTP 401, WebSocket 403) and cross-origin WebSockets."""

    def __init__(self, app: ASGIApp, token: str, port: int) -> None:
        self.app = app
        self.token = token
        self.cookie = cookie_name(port)

    def presented(self, conn: HTTPConnection) -> str:
        auth = conn.headers.get("authorization", "")
        if auth.lower().startswith("bearer "):
            return auth[7:].strip()
        return conn.query_params.get("token") or conn.cookies.get(self.cookie, "")

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        conn = HTTPConnection(scope)
        valid = secrets.compare_digest(self.presented(conn).encode(), self.token.encode())
        if scope["type"] == "http":
            if not valid:
                await PlainTextResponse("401: a valid access token is required", 401)(scope, receive, send)
                return
        else:
            origin = conn.headers.get("origin")
            # A browser always sends Origin; it must be the page's own (http://<the Host it asked for>).
            same_origin = origin is not None and origin == f"http://{conn.headers.get('host', '')}"
            if not (valid and same_origin):
                await send({"type": "websocket.close", "code": 1008})  # before accept: HTTP 403
                return
        await self.app(scope, receive, send)


def make_app(session: ConsoleSession, hub: ConsoleHub, *, token: str, port: int) -> ASGIApp:
    """The console app over a started or startable ``session``."""
    static = files("mmframework.web") / "static"

    async def page(request: Request) -> Response:
        response = Response((static / "index.html").read_bytes(), media_type="text/html", headers=_SECURITY_HEADERS)
        # The page's scripts and socket authenticate with this cookie; the token leaves the address bar.
        response.set_cookie(cookie_name(port), token, httponly=True, samesite="strict", path="/")
        return response

    async def asset(request: Request) -> Response:
        name = request.path_params["name"]
        if name not in STATIC:
            return PlainTextResponse("404: not found", 404)
        return Response((static / name).read_bytes(), media_type=STATIC[name], headers=_SECURITY_HEADERS)

    async def state(request: Request) -> Response:
        return _json(
            {"history": hub.history, "state": hub.state, "question": hub.question, "controller": hub.controller}
        )

    async def scene(request: Request) -> Response:
        return _json(hub.state.get("scene"))

    async def socket(websocket: WebSocket) -> None:
        await websocket.accept()
        client, hello = hub.connect()
        try:
            await websocket.send_text(json.dumps(hello, default=str))
            sender = asyncio.ensure_future(_send_loop(websocket, client))
            receiver = asyncio.ensure_future(_receive_loop(websocket, client, session, hub))
            done, pending = await asyncio.wait({sender, receiver}, return_when=asyncio.FIRST_COMPLETED)
            for task in pending:
                task.cancel()
                with contextlib.suppress(asyncio.CancelledError, WebSocketDisconnect, RuntimeError):
                    await task
            for task in done:
                with contextlib.suppress(WebSocketDisconnect, RuntimeError):
                    task.result()
        finally:
            hub.disconnect(client)

    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette) -> AsyncIterator[None]:
        hub.bind(asyncio.get_running_loop())
        session.start()
        try:
            yield
        finally:
            session.close()

    app = Starlette(
        routes=[
            Route("/", page),
            Route("/static/{name}", asset),
            Route("/favicon.ico", lambda request: Response(status_code=204)),
            Route("/api/state", state),
            Route("/api/scene", scene),
            WebSocketRoute("/ws", socket),
        ],
        lifespan=lifespan,
    )
    return TokenGate(app, token, port)


def _json(data: Any) -> Response:
    # ASCII JSON, as the socket sends: a session log resumed from before text was checked can hold a lone
    # surrogate, which JSONResponse's UTF-8 would turn into a 500 on every later request.
    return Response(json.dumps(data, default=str), media_type="application/json")


async def _send_loop(websocket: WebSocket, client: Client) -> None:
    while True:
        text = await client.queue.get()
        if text is None:
            await websocket.close(code=1013, reason="too far behind; reconnect to catch up")
            return
        await websocket.send_text(text)


async def _receive_loop(websocket: WebSocket, client: Client, session: ConsoleSession, hub: ConsoleHub) -> None:
    """Answer every frame: whatever a browser sends gets a reply or an effect, and the socket stays open.

    Only a disconnect ends the loop; a frame over ``server.WS_MAX_SIZE`` is closed by uvicorn with code 1009.
    """
    limit = RateLimit(MESSAGES_PER_SECOND, MESSAGE_BURST)
    while True:
        frame = await websocket.receive()
        if frame["type"] == "websocket.disconnect":
            raise WebSocketDisconnect(frame.get("code", 1000), frame.get("reason"))
        try:
            reply = _handle(frame, client, session, hub, limit)
        except Exception as exc:  # noqa: BLE001 - a frame the handler did not foresee: refused, the socket stays
            _LOG.error("a console message failed: %s: %s", type(exc).__name__, exc)
            reply = "message refused: it could not be handled (logged)"
        if reply is not None:
            with contextlib.suppress(asyncio.QueueFull):
                client.queue.put_nowait(json.dumps({"type": "error", "text": reply}))


def _handle(
    frame: MutableMapping[str, Any], client: Client, session: ConsoleSession, hub: ConsoleHub, limit: RateLimit
) -> str | None:
    """Carry out one browser frame; the error text to send back, or None."""
    raw = frame.get("text")
    if raw is None:
        size = len(frame.get("bytes") or b"")
        return f"message refused: a binary frame ({size:,} bytes); send a JSON object as text"
    if len(raw) > MAX_MESSAGE:
        return f"message refused: {len(raw)} characters, at most {MAX_MESSAGE}"
    if not limit.allow():
        return "message refused: too many messages; slow down"
    try:
        message = json.loads(raw)
    except json.JSONDecodeError as exc:
        return f"message refused: not JSON ({exc.msg} at column {exc.colno})"
    except RecursionError:
        return "message refused: nested too deeply (send a flat JSON object)"
    except ValueError as exc:  # an integer of more digits than Python converts
        return f"message refused: not JSON we can read ({shorten(str(exc), 100)})"
    if not isinstance(message, dict):
        return f"message refused: not a JSON object (got {_json_kind(message)})"
    kind = message.get("type")
    if kind == "take_control":
        hub.take_control(client)
        return None
    if kind not in ("command", "answer"):
        return f"message refused: unknown type {quote(kind, 60)}"
    if not hub.has_control(client):
        return "you are watching: take control to send commands or answers"
    try:
        if kind == "command":
            session.submit(message.get("text"))
        else:
            session.answer(message.get("text"))
    except ConsoleError as exc:
        return str(exc)
    return None


def _json_kind(value: object) -> str:
    names = {list: "an array", str: "a string", bool: "a boolean", int: "a number", float: "a number"}
    return "null" if value is None else names.get(type(value), type(value).__name__)
