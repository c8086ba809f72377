#!/usr/bin/env python3
"""Writes the f64 reference's per-light scaling scenes into DIR: lights-N.toml for N in 0, 1, 2,
4 and 8, each assets/scenes/lecture-point-light.toml with its light replaced by N point lights
of colour 0.4, light k of N at (-2, 2, 3) turned about the z axis (the view axis) by 360 deg k/N,
so that all are in front and light the same side. docs/performance.md measures them.

    python3 scripts/reference-lights.py DIR
"""
import math
import pathlib
import sys

root = pathlib.Path(__file__).resolve().parent.parent
out = pathlib.Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
text = (root / "assets/scenes/lecture-point-light.toml").read_text()
base = text[: text.index("[[light]]")]
for n in (0, 1, 2, 4, 8):
    lights = []
    for k in range(n):
        a = 2 * math.pi * k / n
        x, y = -2 * math.cos(a) - 2 * math.sin(a), -2 * math.sin(a) + 2 * math.cos(a)
        lights.append(
            f'[[light]]\ntype = "point"\nposition = [{x!r}, {y!r}, 3.0]\ncolor = [0.4, 0.4, 0.4]\n'
        )
    (out / f"lights-{n}.toml").write_text(base + "\n".join(lights))
    print(out / f"lights-{n}.toml")
