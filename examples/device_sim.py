#!/usr/bin/env python3
"""An example device for `qgolog online --device`: a moving-blocks simulator.

It holds its own true counts and answers QGolog's line protocol, one JSON
object per line on stdin, one reply per line on stdout (see docs/ONLINE.md):

    {"do": "move", "from": 1, "to": 3}   -> {"ok": true}   ({"ok": false}: column 1 was empty)
    {"do": "observe", "column": 1}       -> {"quality": "medium"}
    {"do": "counts"}                     -> {"counts": [5, 3, 0, 7, 10]}   (optional, for the report)

Anything else gets {"error": "..."}.  The scale is the paper's
(zero 0, small 1-4, medium 5-8, large 9-12) unless --scale FILE gives a
QGolog scale JSON file.  With --noise E a count at the border of its
interval is seen as the neighbouring quality with probability E (seeded by
--seed).  A count above the top of the scale is seen as the top quality.

    python3 examples/device_sim.py --initial 5,3,0,7,10 [--noise 0.1] [--seed 7]
"""

import argparse
import json
import random
import sys

PAPER = [("zero", 0, 0), ("small", 1, 4), ("medium", 5, 8), ("large", 9, 12)]


def load_scale(path):
    if path is None:
        return PAPER
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    return [(q["name"], q["min"], q["max"]) for q in data["qualities"]]


def seen(scale, noise, rng, count):
    top = scale[-1][2]
    if count > top:
        return scale[-1][0]
    for k, (name, low, high) in enumerate(scale):
        if low <= count <= high:
            u = rng.random()
            if count == low and k > 0:
                if u < noise:
                    return scale[k - 1][0]
                u -= noise
            if count == high and k + 1 < len(scale):
                if u < noise:
                    return scale[k + 1][0]
            return name
    raise ValueError(count)


def answer(request, counts, scale, noise, rng):
    what = request.get("do")
    n = len(counts)
    if what == "move":
        f, t = request.get("from"), request.get("to")
        if not (isinstance(f, int) and isinstance(t, int) and 1 <= f <= n and 1 <= t <= n and f != t):
            return {"error": "bad move %r" % (request,)}
        if counts[f - 1] == 0:
            return {"ok": False}
        counts[f - 1] -= 1
        counts[t - 1] += 1
        return {"ok": True}
    if what == "observe":
        c = request.get("column")
        if not (isinstance(c, int) and 1 <= c <= n):
            return {"error": "bad column %r" % (c,)}
        return {"quality": seen(scale, noise, rng, counts[c - 1])}
    if what == "counts":
        return {"counts": counts}
    return {"error": "unknown request %r" % (what,)}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--initial", required=True, help="true counts, e.g. 5,3,0,7,10")
    p.add_argument("--noise", type=float, default=0.0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--scale", default=None, help="a QGolog scale JSON file")
    args = p.parse_args()
    counts = [int(x) for x in args.initial.split(",")]
    scale = load_scale(args.scale)
    rng = random.Random(args.seed)
    for line in sys.stdin:
        line = line.strip()
        if not line:
            continue
        try:
            request = json.loads(line)
            reply = answer(request, counts, scale, args.noise, rng) if isinstance(request, dict) \
                else {"error": "not an object"}
        except json.JSONDecodeError as e:
            reply = {"error": "malformed JSON: %s" % e}
        sys.stdout.write(json.dumps(reply) + "\n")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
