#!/usr/bin/env python3
"""Random OpenGL scenes with degenerate geometry: lightlab's f64 model against Mesa.

A development instrument, not a test: it needs Mesa's legacy GL through
scripts/mesa-peer/gl_oracle.py (install once with `bash scripts/mesa-peer/setup.sh`), which no test
may need.

    python3 scripts/mesa-degenerate.py [--scenes 200] [--seed 1] [--oracle PATH] [--lightlab BIN]

Each scene is a `model = "opengl"` scene with one or two lights and 16 points in one of the
degenerate cases below, plus a control case of ordinary points. lightlab's `eval` (the CPU f64
path, clamped colour) and Mesa's fixed-function lighting (f32, feedback mode) are given the same
state, and the clamped colours are compared channel by channel.

    l-minus-v   L = −V exactly: a directional light shining along the view ray (infinite
                viewer), or a point light on the ray from the eye through the point, beyond it
                (local viewer). No half vector: no specular term.
    at-point    a point or spot light exactly at the surface point (L = 0).
    edge-90     points in the own plane of a 90° spotlight (on the cone's edge, inside),
                exponent 0 half of the time, light ambient on.
    control     ordinary points and lights.

Mesa deviates from the OpenGL 1.x spec where the shininess is 0 and the light has attenuation
or is a spotlight: it gives (N·H)^0 as (n·l)^(n·l)-like values instead of 1 (the spec's 0^0 = 1
rule; see scripts/mesa-peer/README.md). lightlab follows the spec, so such samples are reported
apart, as "Mesa's shininess-0 deviation", when they differ.

Prints, per case: samples, samples whose colours differ by more than 1e-4 (f32 vs f64) and by
more than one 8-bit step, the largest difference, and the first few differing samples.
"""
import argparse
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_ORACLE = os.path.join(ROOT, "scripts", "mesa-peer", "gl_oracle.py")
TOL = 1e-4
STEP = 1.0 / 255.0


def build_lightlab():
    """Builds lightlab and copies the binary aside (a shared target dir may be rebuilt by
    others while this runs)."""
    out = subprocess.run(
        ["cargo", "build", "--locked", "--bin", "lightlab", "--message-format=json-render-diagnostics"],
        cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True).stdout
    exe = None
    for line in out.splitlines():
        try:
            msg = json.loads(line)
        except ValueError:
            continue
        if msg.get("reason") == "compiler-artifact" and msg.get("executable"):
            exe = msg["executable"]
    if not exe:
        sys.exit("mesa-degenerate: cargo build printed no lightlab executable")
    copy = os.path.join(tempfile.mkdtemp(prefix="lightlab-mesa-"), "lightlab")
    shutil.copy2(exe, copy)
    return copy


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def scale(v, s):
    return [x * s for x in v]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def rnd_vec(r, lo=-1.0, hi=1.0):
    return [round(r.uniform(lo, hi), 3) for _ in range(3)]


def rnd_unit(r):
    while True:
        v = rnd_vec(r)
        if 0.1 < dot(v, v) <= 1.0:
            return v


def rnd_color(r, lo=0.0, hi=1.0):
    return [round(r.uniform(lo, hi), 3) for _ in range(3)]


def toml_vec(v):
    return "[" + ", ".join(repr(float(x)) for x in v) + "]"


def make_scene(r, case):
    """Returns (scene dict in lightlab's terms, points [(position, normal)])."""
    eye = [round(r.uniform(-4, 4), 2), round(r.uniform(0.5, 4), 2), round(r.uniform(2, 5), 2)]
    target = [0.0, 0.0, 0.0]
    local = r.random() < 0.5
    shininess = r.choice([0.0, 1.0, 5.0, 32.0, 128.0, round(r.uniform(0, 128), 2)])
    mat = {
        "ambient": rnd_color(r), "diffuse": rnd_color(r), "specular": rnd_color(r),
        "emission": rnd_color(r, 0, 0.1) if r.random() < 0.3 else [0.0, 0.0, 0.0],
        "shininess": shininess,
    }
    scene = {"eye": eye, "target": target, "local": local, "ambient": rnd_color(r, 0, 0.3),
             "material": mat, "lights": []}
    points = []
    view_dir = unit(sub(eye, target))

    def light(kind, **kw):
        l = {"type": kind, "ambient": rnd_color(r, 0, 0.5), "diffuse": rnd_color(r), "specular": rnd_color(r)}
        l.update(kw)
        scene["lights"].append(l)
        return l

    if case == "l-minus-v":
        for _ in range(16):
            p = rnd_vec(r)
            n = rnd_unit(r)
            points.append((p, n))
        if not local:
            # L = −normalize(direction) = −V: the light shines along the view direction.
            light("directional", direction=scale(view_dir, round(r.uniform(0.5, 3), 2)))
        else:
            # One light per scene, so one point: the light on the ray from the eye through it.
            p = points[0][0]
            v = sub(eye, p)
            pos = sub(p, scale(v, round(r.uniform(0.2, 2.0), 2)))
            points = points[:1]
            light("point", position=pos)
    elif case == "at-point":
        p = rnd_vec(r)
        points = [(p, rnd_unit(r)) for _ in range(16)]
        if r.random() < 0.5:
            light("point", position=p, attenuation=[1.0, round(r.uniform(0, 1), 2), 0.0])
        else:
            light("spot", position=p, direction=rnd_unit(r), cutoff=r.choice([30.0, 90.0]),
                  exponent=r.choice([0.0, 0.0, 2.0]))
    elif case == "edge-90":
        s = rnd_vec(r)
        axis = r.choice([[0, -1, 0], [0, 1, 0], [1, 0, 0], [-1, 0, 0], [0, 0, 1], [0, 0, -1]])
        others = [i for i in range(3) if axis[i] == 0]
        for _ in range(16):
            p = list(s)
            for i in others:
                p[i] = round(s[i] + r.uniform(-2, 2), 3)
            points.append((p, rnd_unit(r)))
        light("spot", position=s, direction=[float(x) for x in axis], cutoff=90.0,
              exponent=r.choice([0.0, 0.0, round(r.uniform(0, 128), 2)]))
    else:  # control
        points = [(rnd_vec(r), rnd_unit(r)) for _ in range(16)]
        kind = r.choice(["directional", "point", "spot"])
        if kind == "directional":
            light("directional", direction=rnd_unit(r))
        elif kind == "point":
            light("point", position=rnd_vec(r, -3, 3), attenuation=[1.0, round(r.uniform(0, 0.5), 2), 0.0])
        else:
            light("spot", position=rnd_vec(r, -3, 3), direction=rnd_unit(r), cutoff=round(r.uniform(5, 90), 1),
                  exponent=round(r.uniform(0, 128), 1))
    return scene, points


def scene_toml(sc):
    m = sc["material"]
    out = ['model = "opengl"', "[camera]", f"eye = {toml_vec(sc['eye'])}", f"target = {toml_vec(sc['target'])}",
           f"local_viewer = {'true' if sc['local'] else 'false'}", "[ambient]", f"color = {toml_vec(sc['ambient'])}",
           "[material]"]
    for k in ("ambient", "diffuse", "specular", "emission"):
        out.append(f"{k} = {toml_vec(m[k])}")
    out.append(f"shininess = {float(m['shininess'])!r}")
    for l in sc["lights"]:
        out += ["[[light]]", f'type = "{l["type"]}"']
        for k in ("ambient", "diffuse", "specular", "position", "direction", "attenuation"):
            if k in l:
                out.append(f"{k} = {toml_vec(l[k])}")
        for k in ("cutoff", "exponent"):
            if k in l:
                out.append(f"{k} = {float(l[k])!r}")
    return "\n".join(out) + "\n"


def oracle_input(sc, points):
    m = sc["material"]
    lights = []
    for l in sc["lights"]:
        g = {"ambient": l["ambient"], "diffuse": l["diffuse"], "specular": l["specular"]}
        if l["type"] == "directional":
            g["position"] = [-x for x in l["direction"]] + [0.0]
        else:
            g["position"] = list(l["position"]) + [1.0]
            a = l.get("attenuation", [1.0, 0.0, 0.0])
            g["constant_attenuation"], g["linear_attenuation"], g["quadratic_attenuation"] = a
        if l["type"] == "spot":
            g["spot_direction"] = l["direction"]
            g["spot_cutoff"] = l["cutoff"]
            g["spot_exponent"] = l["exponent"]
        lights.append(g)
    return {
        "global_ambient": sc["ambient"] + [1.0], "local_viewer": sc["local"], "two_side": False,
        "eye": sc["eye"], "target": sc["target"], "up": [0.0, 1.0, 0.0],
        "lights": lights,
        "material": {k: m[k] for k in ("ambient", "diffuse", "specular", "emission")} | {"shininess": m["shininess"]},
        "points": [{"position": p, "normal": n} for p, n in points],
    }


def mesa_shininess_0_case(sc):
    return sc["material"]["shininess"] == 0.0 and any(
        l["type"] == "spot" or l.get("attenuation", [1.0, 0.0, 0.0]) != [1.0, 0.0, 0.0] for l in sc["lights"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--oracle", default=DEFAULT_ORACLE)
    ap.add_argument("--lightlab", help="lightlab binary (default: cargo build, copied aside)")
    a = ap.parse_args()
    exe = a.lightlab or build_lightlab()
    r = random.Random(a.seed)
    cases = ["l-minus-v", "at-point", "edge-90", "control"]
    reasons = {
        "sh0": "Mesa's shininess-0 deviation (lightlab follows the spec's 0^0 = 1)",
        "l0": "L = 0 (light at the point): Mesa normalises a zero vector (NaN: white, or the light off)",
        "h": "no half vector (|L + V| < 1e-6 in f64): Mesa's f32 L + V is rounding noise, its H arbitrary",
        "edge": "90 deg edge: Mesa's f32 cos(phi) of an in-plane point rounds below its cos 90 = 6e-17",
        "other": "unexplained",
    }
    stats = {c: {"samples": 0, "agree": 0, "max_agree": 0.0, "null": 0, **{k: 0 for k in reasons}, "examples": []}
             for c in cases}
    work = tempfile.mkdtemp(prefix="mesa-degenerate-")
    renderer = "?"
    for i in range(a.scenes):
        case = cases[i % len(cases)]
        sc, points = make_scene(r, case)
        scene_path = os.path.join(work, "scene.toml")
        points_path = os.path.join(work, "points.json")
        with open(scene_path, "w") as f:
            f.write(scene_toml(sc))
        with open(points_path, "w") as f:
            json.dump([{"position": p, "normal": n} for p, n in points], f)
        res = subprocess.run([exe, "eval", scene_path, points_path], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
        if res.returncode != 0:
            sys.exit(f"lightlab eval failed on scene {i} ({case}):\n{res.stderr}\n{scene_toml(sc)}")
        ours = json.loads(res.stdout)["samples"]
        res = subprocess.run([sys.executable, a.oracle, "-"], input=json.dumps(oracle_input(sc, points)),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if res.returncode != 0:
            sys.exit(f"gl_oracle failed on scene {i}:\n{res.stderr}")
        out = json.loads(res.stdout)
        renderer = f"{out['meta']['renderer']}, {out['meta']['version']}"
        if out["meta"].get("gl_errors"):
            sys.exit(f"GL errors on scene {i}: {out['meta']['gl_errors']}")
        st = stats[case]
        for j, (o, c_gl) in enumerate(zip(ours, out["colors"])):
            st["samples"] += 1
            if c_gl is None or any(x is None for x in c_gl[:3]):
                st["null"] += 1
                continue
            d = max(abs(x - y) for x, y in zip(o["color"], c_gl[:3]))
            if d <= TOL:
                st["agree"] += 1
                st["max_agree"] = max(st["max_agree"], d)
                continue
            lights = o["terms"]["lights"]
            # The colour with light k left out: did Mesa drop that light?
            def without(t):
                return [min(max(u - a1 - d1 - s1, 0.0), 1.0) for u, a1, d1, s1 in
                        zip(o["unclamped"], t["ambient"], t["diffuse"], t["specular"])]
            dropped = any(max(abs(x - y) for x, y in zip(without(t), c_gl[:3])) <= TOL for t in lights)
            if mesa_shininess_0_case(sc):
                why = "sh0"
            elif any(t.get("distance") == 0.0 for t in lights):
                why = "l0"
            elif any(t.get("H") == [0.0, 0.0, 0.0] and t["n_dot_l"] > 0 for t in lights):
                why = "h"
            elif case == "edge-90" and dropped:
                why = "edge"
            else:
                why = "other"
            st[why] += 1
            if why == "other" and len(st["examples"]) < 3:
                st["examples"].append((i, j, d, o["color"], c_gl[:3], scene_toml(sc), points[j]))
    print(f"{a.scenes} scenes (seed {a.seed}): lightlab eval (f64) vs Mesa ({renderer}); agree = every channel within {TOL}")
    cols = ["agree", "max_agree"] + list(reasons) + ["null"]
    print(f"{'case':<10} {'samples':>7} " + " ".join(f"{c:>9}" for c in cols))
    for c in cases:
        st = stats[c]
        vals = [f"{st['agree']:>9}", f"{st['max_agree']:>9.1e}"] + [f"{st[k]:>9}" for k in reasons] + [f"{st['null']:>9}"]
        print(f"{c:<10} {st['samples']:>7} " + " ".join(vals))
    print("\ncolumns: max_agree = largest difference among agreeing samples; null = Mesa returned NaN")
    for k, v in reasons.items():
        print(f"  {k:<6} {v}")
    for c in cases:
        for (i, j, d, co, cg, text, pt) in stats[c]["examples"]:
            print(f"\n{c}: scene {i} point {j} {pt}: lightlab {co} Mesa {cg} (diff {d:.3g})\n{text}")


if __name__ == "__main__":
    main()
