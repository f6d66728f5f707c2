#!/usr/bin/env python3
"""A device for `qgolog run --device`: executes actions by logging them.

    golog_device.py OUTCOME... [--exog N ACTION]

Each request is {"do": "execute", "action": A, "sensing": bool}.  A
sensing action gets the next OUTCOME as "outcome"; after the Nth action
the reply also carries "exog": [ACTION].
"""
import json
import sys

args = sys.argv[1:]
exog_after, exog_action = None, None
if "--exog" in args:
    i = args.index("--exog")
    exog_after, exog_action = int(args[i + 1]), args[i + 2]
    args = args[:i] + args[i + 3:]
outcomes = list(args)
done = 0
for line in sys.stdin:
    request = json.loads(line)
    reply = {}
    if request.get("sensing"):
        reply["outcome"] = outcomes.pop(0) if outcomes else None
        if reply["outcome"] is None:
            del reply["outcome"]
    done += 1
    if exog_after is not None and done == exog_after:
        reply["exog"] = [exog_action]
    print(json.dumps(reply), flush=True)
