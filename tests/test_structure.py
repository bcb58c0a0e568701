"""The code-structure standard (docs/contributing.md: "no module over ~600 lines or function
over ~60 without a reason"): every module of src/shipsim is at most MAX_MODULE_LINES lines
and every function or method at most MAX_FUNCTION_LINES, except the allow-listed ones below,
each with its reason. An allow-list entry that no longer exceeds its limit fails too, so the
list stays true and cannot hide a new offender behind an old name."""

from __future__ import annotations

import ast
from pathlib import Path

import shipsim

#: Longest module [lines, as ``wc -l`` counts them].
MAX_MODULE_LINES = 600
#: Longest function or method [lines from its ``def`` line to its last line, docstring
#: included, decorators not].
MAX_FUNCTION_LINES = 60

#: Modules allowed above MAX_MODULE_LINES: path under src/shipsim -> reason.
MODULE_ALLOW: dict[str, str] = {}

#: Functions allowed above MAX_FUNCTION_LINES: "path:qualified.name" -> reason.
FUNCTION_ALLOW: dict[str, str] = {
    # One compiled (numba) loop: the RK4 steps, the exact actuator ramps, the stop conditions
    # located inside the step and the recording share their locals in one frame; split into
    # jitted helpers they would pass a dozen arrays and scalars per step of the hot loop.
    "engine/kernel.py:_protocol_loop":
        "compiled protocol loop (RK4, ramps, in-step events) kept in one numba frame",
    # The compiled right-hand side: the general equations of motion with every family's
    # dispatcher call and the current/wind kinematics; the family physics already lives in
    # components/ and models/, what is left is the one sum of forces the engine inlines.
    "engine/rhs.py:_derivatives":
        "compiled right-hand side: one inlined sum of the families' forces and the EOM",
}

SRC = Path(shipsim.__file__).parent


def _function_lengths(tree: ast.Module) -> dict[str, int]:
    """Qualified name (``Class.method``, ``outer.inner``) -> length [lines] of every function
    and method in ``tree``."""
    out: dict[str, int] = {}

    def visit(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef):
                name = prefix + child.name
                assert child.end_lineno is not None
                out[name] = child.end_lineno - child.lineno + 1
                visit(child, name + ".")
            elif isinstance(child, ast.ClassDef):
                visit(child, prefix + child.name + ".")
            else:
                visit(child, prefix)

    visit(tree, "")
    return out


def _measure(root: Path) -> tuple[dict[str, int], dict[str, int]]:
    """(module path -> lines, "path:function" -> lines) for every .py file under ``root``."""
    modules: dict[str, int] = {}
    functions: dict[str, int] = {}
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root).as_posix()
        text = path.read_text(encoding="utf-8")
        modules[rel] = len(text.splitlines())
        for name, n in _function_lengths(ast.parse(text, filename=str(path))).items():
            functions[f"{rel}:{name}"] = n
    return modules, functions


MODULES, FUNCTIONS = _measure(SRC)


def test_the_scan_sees_the_package() -> None:
    """The scan reads the whole package: the CLI, the result and the compiled kernel, with
    the lengths the files have (a scan of the wrong folder would pass everything)."""
    assert {"cli.py", "result.py", "engine/kernel.py", "manoeuvres/standard.py"} <= set(MODULES)
    assert len(MODULES) > 100
    assert FUNCTIONS["cli.py:main"] > 10
    assert "result.py:Result.from_raw" in FUNCTIONS


def test_function_lengths_are_measured_from_def_to_last_line(tmp_path: Path) -> None:
    """A synthetic module: a 62-line method and a 3-line nested function, measured as such
    (the def line through the last line, decorators not counted)."""
    body = "\n".join(f"        x{i} = {i}" for i in range(60))
    (tmp_path / "m.py").write_text(
        "class C:\n    @staticmethod\n    def long() -> None:\n        '''doc'''\n"
        f"{body}\n\n\ndef outer() -> None:\n    def inner() -> None:\n        pass\n\n"
        "    inner()\n")
    modules, functions = _measure(tmp_path)
    assert functions["m.py:C.long"] == 62
    assert functions["m.py:outer.inner"] == 2
    assert functions["m.py:outer"] == 5
    assert modules["m.py"] == 71  # class and decorator, 62, 2 blank, 5


def test_no_module_over_the_limit() -> None:
    over = {m: n for m, n in MODULES.items() if n > MAX_MODULE_LINES and m not in MODULE_ALLOW}
    assert not over, (f"modules over {MAX_MODULE_LINES} lines (split them along a real seam, "
                      f"or allow-list one with its reason): {over}")


def test_no_function_over_the_limit() -> None:
    over = {f: n for f, n in FUNCTIONS.items()
            if n > MAX_FUNCTION_LINES and f not in FUNCTION_ALLOW}
    assert not over, (f"functions over {MAX_FUNCTION_LINES} lines (break them into named "
                      f"helpers, or allow-list one with its reason): {over}")


def test_allow_lists_name_real_offenders() -> None:
    """Every allow-listed module and function exists and is still over its limit (an entry
    that has been split must leave the list)."""
    stale = [m for m in MODULE_ALLOW if MODULES.get(m, 0) <= MAX_MODULE_LINES]
    stale += [f for f in FUNCTION_ALLOW if FUNCTIONS.get(f, 0) <= MAX_FUNCTION_LINES]
    assert not stale, f"allow-list entries no longer over the limit (remove them): {stale}"
    assert all(reason.strip() for reason in (*MODULE_ALLOW.values(), *FUNCTION_ALLOW.values()))


def test_entry_points_survive_the_split() -> None:
    """``python -m shipsim`` runs the command (shipsim/__main__.py), and the console script's
    target (pyproject: ``shipsim = "shipsim.cli:main"``) and the names tests and users import
    from the split modules' old homes are still there."""
    import os
    import subprocess
    import sys
    import tomllib

    from shipsim import cli, result
    from shipsim.control import berthing
    from shipsim.manoeuvres import standard
    from shipsim.metrics import standard as metrics_standard
    from shipsim.plotting import figures

    # The checkout's pyproject, found from this file: under CI the package is installed
    # into site-packages (``pip install .``), so it is not beside the package.
    pyproject = Path(__file__).resolve().parents[1] / "pyproject.toml"
    project = tomllib.loads(pyproject.read_text(encoding="utf-8"))
    assert project["project"]["scripts"]["shipsim"] == "shipsim.cli:main"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(SRC.parent), os.environ.get("PYTHONPATH", "")])}
    done = subprocess.run([sys.executable, "-m", "shipsim", "--help"], capture_output=True,
                          text=True, env=env, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("usage: shipsim")
    assert callable(cli.main) and callable(cli._parser) and callable(cli._vessel)
    assert cli.TURNING_RUDDER_DEG == 35.0 and cli.ZIGZAG_RUDDER_DEG == 10.0  # MSC.137(76)
    assert result.IMO_STOPPING_L == 15.0  # MSC.137(76) 5.3.3
    assert berthing.berth_command is not None and berthing.plot_berthing is not None
    assert standard.FuelOrder.__module__ == "shipsim.manoeuvres.orders"
    assert metrics_standard.TurningMetrics.__module__ == "shipsim.metrics.results"
    assert all(callable(getattr(figures, n)) for n in ("_finish", "_new_figure", "_style",
                                                        "hull_outline"))
