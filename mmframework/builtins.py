"""Built-in features, loaded as a plugin exactly like third-party ones."""

from __future__ import annotations
