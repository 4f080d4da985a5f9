"""Reads RViz 1.14's Displays panel from a screenshot crop: is it drawn, and is every status in it OK?

    python tools/rviz_status.py [--drawn] PANEL.png

RViz draws the name of a display or status that warns or fails in StatusProperty's colours (warn 192,128,0;
error 192,32,32 as drawn); an OK panel has none of them in its names, on its white background. The icons'
column is left out: the Odometry display's own icon is red. Exit 0 when OK (with ``--drawn``: when the panel
has been drawn at all), 1 with one line otherwise.
"""

from __future__ import annotations

import sys

import numpy as np
from PIL import Image

MARKS = {"warning": [(192, 128, 0)], "error": [(192, 32, 32)]}
NAMES_FROM_X = 42
"""Where the names start, right of the tree's arrows and the displays' icons."""
WITHIN = 40
SEEN = 20
"""Pixels of a warning or error colour that make a status not OK (anti-aliasing leaves a few elsewhere)."""


def main(argv: list[str]) -> int:
    drawn_only = argv[:1] == ["--drawn"]
    path = argv[-1]
    panel = np.asarray(Image.open(path).convert("RGB"), dtype=np.int16)
    pixels = panel.reshape(-1, 3)
    names = panel[:, NAMES_FROM_X:].reshape(-1, 3)
    white = float(np.mean(np.all(pixels == 255, axis=1)))
    if white < 0.5:
        print(f"rviz-status: the Displays panel is not drawn in {path} ({white:.0%} white)")
        return 1
    if drawn_only:
        return 0
    found = {
        name: int(sum(np.sum(np.all(np.abs(names - colour) <= WITHIN, axis=1)) for colour in colours))
        for name, colours in MARKS.items()
    }
    bad = {name: n for name, n in found.items() if n > SEEN}
    if bad:
        seen = ", ".join(f"{n} {name} pixels" for name, n in bad.items())
        print(f"rviz-status: RViz's status is not OK in {path} ({seen})")
        return 1
    print(f"rviz-status: Global Status OK in {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
