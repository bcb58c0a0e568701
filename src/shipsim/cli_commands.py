"""The ``shipsim`` commands that run no manoeuvre of the command line's own (``vessels``,
``vessel``, ``squat``, ``steady``, ``run``, ``demo``, ``validate``) and the checks and outputs
every command shares. Called by ``shipsim.cli``; imports nothing heavy at module level."""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

from shipsim import units
from shipsim._io import check_output_path
from shipsim.errors import CapabilityError, InputError, OutputPathError

if TYPE_CHECKING:
    from shipsim.result import Result
    from shipsim.vessel.loader import Vessel


def vessel_of(args: argparse.Namespace) -> Vessel:
    """The vessel of ``--vessel`` in the ``--formulation`` (memoised loading)."""
    from shipsim.vessel.loader import load_vessel

    return load_vessel(args.vessel).with_formulation(args.formulation)


def check_fuel(fuel_lbh: float, name: str, w_max: float) -> None:
    """``--fuel`` [lb/h] against the plant limit ``w_max`` [kg/s] of vessel ``name``."""
    top = units.kgs_to_lbh(w_max)
    if not (math.isfinite(fuel_lbh) and fuel_lbh >= 0.0):
        raise InputError(f"--fuel {fuel_lbh:g}: expected a flow >= 0 lb/h, at most "
                         f"{name}'s fuel_max {top:.6g} lb/h")
    if fuel_lbh > top * (1.0 + 1e-9):
        raise InputError(f"--fuel {fuel_lbh:g}: beyond {name}'s plant limit fuel_max = "
                         f"{top:.6g} lb/h ([machinery].fuel_max)")


def check_outputs(args: argparse.Namespace) -> None:
    """--save and --plot paths checked before the run (a run is never lost to its output)."""
    for flag in ("save", "plot"):
        path = getattr(args, flag, None)
        if path is not None:
            check_output_path(path, f"--{flag}", overwrite=bool(getattr(args, "overwrite",
                                                                        False)))


def check_out_folder(out: Path, option: str) -> None:
    """A report folder: not an existing file; it, or the folder it will be made in, writable."""
    if out.exists() and not out.is_dir():
        raise OutputPathError(f"{option} {out}: is an existing file, not a folder; choose "
                              "another path")
    check_output_path(out / "report.probe" if out.is_dir() else out, option)


def write_outputs(args: argparse.Namespace, res: Result) -> None:
    """Write ``--save`` (NetCDF) and ``--plot`` (figure) of a run, each noted on stderr."""
    if args.save is not None:
        res.to_netcdf(args.save)
        print(f"saved {args.save}", file=sys.stderr)
    if args.plot is not None:
        res.plot(save=args.plot)
        print(f"plotted {args.plot}", file=sys.stderr)


def report_grounding(res: Result) -> None:
    """A grounded run's one line on stderr (its metrics carry ``grounded``, no verdict)."""
    if res.grounding is not None:
        print(f"shipsim: {res.grounding.one_line()}", file=sys.stderr)


def vessels_command(args: argparse.Namespace) -> int:
    """`shipsim vessels`: each built-in vessel, its formulations (default marked), data
    variants and capabilities."""
    from shipsim.vessel.loader import builtin_vessels, load_vessel

    rows = []
    for name in builtin_vessels():
        v = load_vessel(name)
        rows.append({"name": name, "title": v.title, "formulations": list(v.formulations),
                     "default_formulation": v.default_formulation,
                     "variants": list(v.variants), "capabilities": list(v.capabilities)})
    if args.json:
        print(json.dumps(rows))
        return 0
    for r in rows:
        forms = ", ".join(f"{f}*" if f == r["default_formulation"] else f
                          for f in r["formulations"])
        print(f"{r['name']:<16} {r['title']}")
        print(f"{'':<16} formulations: {forms}; variants: {', '.join(r['variants']) or '-'}")
        print(f"{'':<16} capabilities: {', '.join(r['capabilities']) or '-'}")
    print("(* default formulation; a variant is loaded as NAME:VARIANT)")
    return 0


def vessel_command(args: argparse.Namespace) -> int:
    """``shipsim vessel show|check|estimate``: check loads every formulation and data variant
    and prints each distinct warning once."""
    if args.vessel_command == "estimate":
        return int(args.handler(args))
    from shipsim.vessel.loader import load_vessel

    if args.vessel_command == "show":
        v = load_vessel(args.name, formulation=args.formulation)
        print(json.dumps(v.summary(), indent=2))
        return 0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        v = load_vessel(args.file)
        checked = [f"formulation {f}" for f in v.formulations]
        for f in v.formulations:  # every formulation, and every data variant of each
            load_vessel(args.file, formulation=f)
            for var in v.variants:
                load_vessel(args.file, variant=var, formulation=f)
        checked += [f"variant {var}" for var in v.variants]
    for msg in dict.fromkeys(str(w.message) for w in caught):
        print(f"warning: {msg}")
    print(f"{args.file}: valid vessel file ({v.name}: {v.title}; checked "
          f"{', '.join(checked)})")
    return 0


def squat_command(args: argparse.Namespace) -> int:
    """``shipsim squat``: squat and under-keel clearance over speed by every method."""
    from shipsim.squat import DEFAULT_METHOD, METHODS, SquatInput, squat_table
    from shipsim.vessel.loader import load_vessel

    v = load_vessel(args.vessel)
    p = v.particulars
    if not (math.isfinite(args.depth) and args.depth > p["d"]):
        raise InputError(f"--depth {args.depth:g}: expected a depth beyond {v.name}'s "
                         f"draught {p['d']:g} m")
    if not (math.isfinite(args.step) and args.step > 0.0):
        raise InputError(f"--step {args.step:g}: expected a speed step > 0 kn")
    top = (math.ceil(units.ms_to_knots(v.U_0)) if args.max_speed is None
           else args.max_speed)
    n = int(math.floor(top / args.step + 1e-9))
    speeds = [round(args.step * (i + 1), 6) for i in range(n)]
    s = SquatInput(L=p["L_pp"], B=p["B"], d=p["d"], C_B=p["C_b"], h=args.depth,
                   width=args.width)
    rows = squat_table(s, speeds)
    if args.json:
        print(json.dumps(rows))
        return 0
    names = list(METHODS)
    print(f"{v.name}: h = {args.depth:g} m, h/d = {args.depth / p['d']:.3g}, "
          + ("open water" if args.width is None else f"channel width {args.width:g} m")
          + f"; default method {DEFAULT_METHOD}")
    print(f"{'kn':>6} {'F_nh':>6} " + " ".join(f"{n + ' sq/ukc':>18}" for n in names))
    for r in rows:
        sq_, uk = r["squat_m"], r["ukc_m"]
        assert isinstance(sq_, dict) and isinstance(uk, dict)
        print(f"{r['speed_kn']:>6g} {r['F_nh']:>6.3f} "
              + " ".join(f"{sq_[n]:>8.2f}/{uk[n]:<9.2f}" for n in names))
    return 0


def steady_command(args: argparse.Namespace) -> int:
    """``shipsim steady``: the steady straight run at a speed or a fuel flow."""
    from shipsim.simulation import operating_point

    if args.fuel is not None and args.speed is not None:
        raise ValueError("shipsim steady: give --speed or --fuel, not both")
    if args.fuel is not None:
        v = vessel_of(args)
        if v.machinery is None:
            raise CapabilityError(f"--fuel {args.fuel:g}: {v.name} has no propulsion plant "
                                  "([machinery]); give --speed")
        check_fuel(args.fuel, v.name, float(v.machinery["fuel_max"]))
    op = operating_point(args.vessel,
                         speed=None if args.speed is None else units.knots_to_ms(args.speed),
                         fuel=None if args.fuel is None else units.lbh_to_kgs(args.fuel),
                         formulation=args.formulation)
    d = op.as_dict()
    if args.json:
        print(json.dumps(d))
        return 0
    print(f"{op.vessel}: steady straight run at {units.ms_to_knots(op.speed_mps):.3f} kn")
    for key, value in d.items():
        if key != "vessel":
            print(f"  {key:<22} {'-' if value is None else f'{value:.6g}'}")
    if op.fuel_flow_kg_s is not None:
        print(f"  (fuel {units.kgs_to_lbh(op.fuel_flow_kg_s):.1f} lb/h, engine torque "
              f"{units.nm_to_lbft(op.engine_torque_Nm or 0.0):.0f} lbf ft, thrust "
              f"{units.newton_to_lbf(op.thrust_N):.0f} lbf)")
    return 0


def run_scenario_command(args: argparse.Namespace) -> int:
    """``shipsim run``: a scenario file, its outputs and its metrics."""
    from shipsim.scenario import load_scenario

    check_outputs(args)
    res = load_scenario(args.scenario).with_depth(
        args.depth, squat_method=args.squat_method).run()
    write_outputs(args, res)
    report_grounding(res)
    m = res.metrics()
    print(json.dumps(m) if args.json else "\n".join(
        f"  {k:<22} {v:.6g}" if isinstance(v, float) else f"  {k:<22} {v}"
        for k, v in m.items()))
    return 0


def demo_command(args: argparse.Namespace) -> int:
    """``shipsim demo``: the report folder."""
    from shipsim.report import demo

    check_out_folder(args.out, "--out")
    folder = demo(vessel=args.vessel, out=args.out, depth=args.depth)
    print(f"report written to {folder / 'report.md'}")
    return 0


def validate_command(args: argparse.Namespace) -> int:
    """``shipsim validate``: the destroyer report or the KCS turning circles."""
    if args.case == "destroyer":
        from shipsim.validation import destroyer as validation_destroyer

        if args.out is not None:
            check_out_folder(args.out, "--out")
        report = validation_destroyer.reproduce(out=args.out)
        print(json.dumps(report.as_dict()) if args.json else report.format())
        return 0
    from shipsim.validation import kcs as validation

    rows, cond = validation.kcs_turning(propeller=args.propeller, formulation=args.formulation)
    if args.json:
        print(json.dumps({"conditions": cond, "rows": [
            {"side": r.side, "quantity": r.quantity, "simulated": r.simulated,
             "experiment": r.experiment, "cfd": r.cfd, "error": r.error,
             "cfd_error": r.cfd_error} for r in rows]}))
    else:
        print(validation.format_table(rows, cond))
    return 0
