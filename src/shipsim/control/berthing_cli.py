"""``shipsim berth``: the argument parser and the handler (light: the berthing controller is
imported when the command runs)."""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from shipsim import units


def _pair(flag: str, text: str | None) -> tuple[float, float]:
    """'KN:DEG' -> (m/s, rad); absent -> (0, 0)."""
    if text is None:
        return 0.0, 0.0
    try:
        kn, deg = (float(x) for x in text.split(":"))
    except ValueError:
        raise ValueError(f"{flag} {text!r}: expected SPEED_KN:DIRECTION_DEG") from None
    if not (math.isfinite(kn) and kn >= 0.0 and math.isfinite(deg)):
        raise ValueError(f"{flag} {text!r}: speed must be >= 0 kn and the direction finite")
    return units.knots_to_ms(kn), units.deg_to_rad(deg)


def berth_command(args: argparse.Namespace) -> int:
    """Handler of ``shipsim berth``: the berth, environment and speed from the options, the
    run (shipsim.control.berthing.berthing), its plan view and metrics."""
    from shipsim import grounding
    from shipsim.control.berthing import (
        APPROACH_SPEED,
        Berth,
        berthing,
        default_berth,
        plot_berthing,
    )
    from shipsim.environment import Environment
    from shipsim.simulation import check_depth
    from shipsim.squat import DEFAULT_METHOD
    from shipsim.vessel.loader import load_vessel

    v = load_vessel(args.vessel)
    if args.berth is None:
        b = default_berth(v, side=args.side)
    else:
        try:
            x, y, h = (float(p) for p in args.berth.split(":"))
        except ValueError:
            raise ValueError(f"--berth {args.berth!r}: expected X:Y:HEADING (m, m, deg)") \
                from None
        b = Berth(x=x, y=y, heading=units.deg_to_rad(h), side=args.side)
    cur, wind = _pair("--current", args.current), _pair("--wind", args.wind)
    env = Environment(current_speed=cur[0], current_direction=cur[1], wind_speed=wind[0],
                      wind_direction=wind[1], depth=getattr(args, "depth", None))
    speed = APPROACH_SPEED if args.speed is None else units.knots_to_ms(args.speed)
    check_depth(v, env, speed)
    run = berthing(v, berth=b, environment=env, bow_thruster=not args.no_bow_thruster,
                   speed=speed)
    if env.depth is not None:
        extra, event = grounding.summary(run.raw, v, env.depth, DEFAULT_METHOD)
        run.metrics.update(extra)
        if event is not None:
            print(f"shipsim: {event.one_line()}", file=sys.stderr)
    if args.plot is not None:
        plot_berthing(run, save=args.plot)
    m = run.metrics
    if args.json:
        print(json.dumps(m))
    else:
        print(f"{v.name}: berthing at ({b.x:.1f} m, {b.y:.1f} m, "
              f"{math.degrees(b.heading):.1f} deg), quay to {b.side}")
        for k, val in m.items():
            print(f"  {k:<28} {val:.4g}" if isinstance(val, float) else f"  {k:<28} {val}")
    return 0


def add_berth_command(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Add ``shipsim berth`` to ``subparsers``; its handler is :func:`berth_command`."""
    p = subparsers.add_parser("berth", help="automatic berthing: designated course, speed "
                              "schedule to rest, lateral approach alongside (seed 001 Fig. 12)")
    p.add_argument("--vessel", default="research-vessel")
    p.add_argument("--berth", default=None, metavar="X:Y:HEADING",
                   help="target midship position [m, earth frame from the start] and heading "
                        "alongside [deg] (default 3 L ahead, 1 L to --side, heading as at "
                        "the start)")
    p.add_argument("--side", choices=("starboard", "port"), default="starboard",
                   help="side of the quay (default starboard)")
    p.add_argument("--wind", default=None, metavar="KN:DEG",
                   help="steady wind: speed [kn], direction it comes from [deg]")
    p.add_argument("--current", default=None, metavar="KN:DEG",
                   help="uniform current: speed [kn], direction it sets towards [deg]")
    p.add_argument("--no-bow-thruster", action="store_true",
                   help="leave the thruster(s) forward of midship unused")
    p.add_argument("--speed", type=float, default=None,
                   help="approach speed [kn] (default 2 kn)")
    p.add_argument("--depth", type=float, default=None, metavar="METRES",
                   help="water depth [m] (default: deep water): the shallow-water corrections, "
                        "and the least under-keel clearance (min_ukc_m, squat by "
                        "shipsim.squat's default method) in the metrics")
    p.add_argument("--plot", type=Path, default=None, help="write the plan view (PNG/PDF)")
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")
    p.set_defaults(handler=berth_command)
    return p
