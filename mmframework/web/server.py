"""Starts the console: binds the socket, prints the one URL with its token, and runs uvicorn."""

from __future__ import annotations

import ipaddress
import socket
import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from mmframework.errors import MmfError

from .app import make_app, new_token
from .console import ConsoleSession, shown_event
from .hub import ConsoleHub

if TYPE_CHECKING:
    import uvicorn

    from mmframework.manager.manager import MissionManager
    from mmframework.plugins import PluginHost

    from .live import LiveFeed

LOOPBACK = "127.0.0.1"
WS_MAX_SIZE = 1024 * 1024
"""uvicorn closes a WebSocket whose message is larger, with code 1009; the app refuses a message over
``app.MAX_MESSAGE`` with a reply, so anything a browser's field can hold gets an answer, not a closed socket."""


def is_loopback(bind: str) -> bool:
    """Whether ``bind`` (an address or a host name) reaches this machine only: 127.0.0.0/8, ::1, localhost."""
    try:
        return ipaddress.ip_address(bind.strip("[]")).is_loopback
    except ValueError:
        pass
    try:
        found = socket.getaddrinfo(bind, None, proto=socket.IPPROTO_TCP)
    except (OSError, UnicodeError):
        return False
    return bool(found) and all(ipaddress.ip_address(str(info[4][0]).split("%")[0]).is_loopback for info in found)


def check_port(port: int) -> int:
    """``port`` when it is a TCP port (0 picks a free one).

    Raises:
        MmfError: outside 0 to 65535.
    """
    if not 0 <= port <= 65535:
        raise MmfError(f"--port {port}: a TCP port is 0 to 65535 (0 picks a free one)")
    return port


@dataclass
class Console:
    """A console ready to run: its URL (with the token) and the uvicorn server behind it."""

    url: str
    token: str
    session: ConsoleSession
    hub: ConsoleHub
    server: uvicorn.Server
    sock: socket.socket

    def run(self) -> None:
        """Serve until interrupted (Ctrl-C) or ``stop``; the manager thread stops with it."""
        try:
            self.server.run(sockets=[self.sock])
        finally:
            self.sock.close()

    def start_in_thread(self) -> threading.Thread:
        """Serve on a background thread (tests, benchmarks); returns once the server accepts connections."""
        thread = threading.Thread(target=self.run, name="mmf-console", daemon=True)
        thread.start()
        started = threading.Event()

        def wait() -> None:
            while not self.server.started and thread.is_alive():
                started.wait(0.02)

        wait()
        if not self.server.started:
            raise MmfError("the console server did not start")
        return thread

    def stop(self) -> None:
        """Ask the server to shut down (the manager thread stops in its lifespan exit)."""
        self.server.should_exit = True


def open_console(
    manager: MissionManager,
    host: PluginHost,
    history: list[dict[str, object]],
    *,
    bind: str = LOOPBACK,
    port: int = 0,
    log: Callable[[str], None] | None = None,
    live: LiveFeed | None = None,
) -> Console:
    """A console over ``manager``, bound to ``bind:port`` (0 picks a free port).

    Args:
        manager: an open manager; the console takes over its operator and event callbacks.
        host: the plugin host, for the vehicle's scene.
        history: the session log so far, which a reload or a second browser shows.
        bind: the address to listen on; loopback unless the operator asks for another.
        port: the TCP port; 0 for any free one.
        log: where uvicorn's access and error lines go; None keeps only warnings.
        live: a live vehicle's feed (`mmf serve --ros`): its map replaces the plugin's scene, and it starts
            and stops with the manager's thread.
    """
    import uvicorn

    check_port(port)
    if bind.startswith("[") and bind.endswith("]"):
        bind = bind[1:-1]  # an IPv6 address as a URL writes it: [::1]
    try:
        sock = socket.socket(socket.AF_INET6 if ":" in bind else socket.AF_INET, socket.SOCK_STREAM)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind((bind, port))
        # Listening now, not when uvicorn starts: the URL is printed before, and a browser (or a test) that
        # opens it at once waits in the backlog (uvicorn's size) instead of being refused.
        sock.listen(2048)
    except OSError as exc:
        raise MmfError(f"cannot listen on {bind}:{port}: {exc.strerror or exc}") from None
    actual = sock.getsockname()[1]
    token = new_token()
    # Plan events' prompts and failures' tracebacks stay in the session log (console.LOG_ONLY).
    hub = ConsoleHub([shown_event(event) for event in history])
    session = ConsoleSession(manager, host, hub, live)
    app = make_app(session, hub, token=token, port=actual)
    config = uvicorn.Config(
        app,
        log_level="info" if log is not None else "warning",
        access_log=log is not None,
        ws_max_size=WS_MAX_SIZE,
        # Compressing every message once per browser costs the manager's process CPU; the messages are small.
        ws_per_message_deflate=False,
        ws="websockets-sansio",
        lifespan="on",
    )
    shown = f"[{bind}]" if ":" in bind else bind
    url = f"http://{shown}:{actual}/?token={token}"
    return Console(url, token, session, hub, uvicorn.Server(config), sock)
