"""`mmf serve`: the mission manager's operator console in the browser.

The manager runs on its own thread (``console.ConsoleSession``); an ASGI app (``app.make_app``, Starlette under
uvicorn) serves a plain HTML/CSS/JS page and one WebSocket per browser. Everything the manager does reaches
the browsers through ``hub.ConsoleHub``, which never blocks the manager: each browser has a bounded queue,
and a browser that falls behind is disconnected and catches up from the session history when it reconnects.
"""
