"""Where rospy comes from and whether a master answers: the checks that turn a missing ROS into one line."""

from __future__ import annotations

import os
import socket
import xmlrpc.client
from typing import Any

from mmframework.link.errors import LinkError

DEFAULT_MASTER = "http://localhost:11311"


def master_uri() -> str:
    """``ROS_MASTER_URI``, or the ROS default."""
    return os.environ.get("ROS_MASTER_URI") or DEFAULT_MASTER


def require_rospy() -> None:
    """Raises ``LinkError`` when rospy cannot be imported (``make setup-ros``)."""
    try:
        import rospy  # noqa: F401
    except ImportError as exc:
        msg = f"ROS 1 is not importable here ({exc}); run `make setup-ros` (Debian: apt-get install python3-rospy)"
        raise LinkError(msg) from None


def require_master(timeout: float = 2.0) -> str:
    """The master URI after checking that a master answers there.

    Raises:
        LinkError: nothing answers at ``ROS_MASTER_URI`` (one line naming it).
    """
    uri = master_uri()
    answered, reason = probe_pid(uri, timeout)
    if answered is None:
        msg = f"no ROS master at ROS_MASTER_URI={uri} ({reason}); start roscore or point ROS_MASTER_URI at the vehicle"
        raise LinkError(msg)
    if not answered:
        raise LinkError(f"the ROS master at ROS_MASTER_URI={uri} did not answer getPid")
    return uri


def probe_pid(api: str, timeout: float) -> tuple[bool | None, str]:
    """Ask the XML-RPC server at ``api`` (a master or a node) for ``getPid`` within ``timeout`` seconds.

    Returns:
        (True, "") when it answers with success, (False, "") when it answers otherwise, and (None, why) when
        nothing answers (``why``: the socket error or the exception's name).
    """
    previous = socket.getdefaulttimeout()
    socket.setdefaulttimeout(timeout)
    try:
        with xmlrpc.client.ServerProxy(api) as proxy:
            answer: Any = proxy.getPid("/mmf_probe")
        return answer[0] == 1, ""
    except (OSError, xmlrpc.client.Error, ValueError) as exc:
        return None, exc.strerror if isinstance(exc, OSError) and exc.strerror else type(exc).__name__
    finally:
        socket.setdefaulttimeout(previous)
