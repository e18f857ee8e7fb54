"""The ``mjsnap`` command line.  This is the edge: parsing, printing and file writes live here.

One module per command group; ``args`` holds the shared argument builders.  Each
command validates through the library's constructors, so a value is checked once.
"""

from __future__ import annotations

import io
import os
import re
import sqlite3
import sys
import warnings
from typing import Sequence, TextIO

from .._version import __version__
from ..errors import InputError, Interrupted, OutputError
from . import paper_command, run_commands, snapfit_command, sweep_commands, theory_commands, view_command
from .args import Parser

# One BLAS thread, set before numpy loads (nothing above imports it; the commands import it when they run):
# MuJoCo and the theory's small solves use one core per process (a sweep's parallelism is its processes), and
# OpenBLAS's thread pool spun forever at start under ulimit -v (issue 28).  A user's own setting wins.
for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")


def build_parser() -> Parser:
    parser = Parser(prog="mjsnap", description=(
        "Mechanics of a curved elastic shell pressed into a rigid hole: linear theory, "
        "nonlinear elastica, and MuJoCo simulation. Angles are given over π, as in the paper."))
    parser.add_argument("--version", action="version", version=f"mjsnap {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for group in (theory_commands, run_commands, sweep_commands, snapfit_command, paper_command, view_command):
        group.add_commands(commands)
    return parser


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    print(f"mjsnap: warning: {message}", file=sys.stderr)


def _os_error_text(error: OSError) -> str:
    where = f" ({error.filename})" if error.filename else ""
    return f"could not write{where}: {error.strerror or error}; nothing was left half-written"


#: A value that starts with a minus and a digit: a negative number or an axis spec (-0.1:0.1:5, -0.1,0.1).
_NEGATIVE = re.compile(r"^-\.?\d")


def _negative_values(argv: list[str]) -> list[str]:
    """``--offset -0.1:0.1:5`` as ``--offset=-0.1:0.1:5``: argparse takes a token that starts with "-" and is not
    a plain number for an option, so an axis spec with a negative start would be refused."""
    joined: list[str] = []
    k = 0
    while k < len(argv):
        token = argv[k]
        if (token.startswith("--") and "=" not in token and k + 1 < len(argv) and _NEGATIVE.match(argv[k + 1])):
            joined.append(f"{token}={argv[k + 1]}")
            k += 2
            continue
        joined.append(token)
        k += 1
    return joined


#: Names of the process's standard output.
_STDOUT_NAMES = ("/dev/stdout", "/dev/fd/1", "/proc/self/fd/1", "-")


def _writes_to_stdout(args) -> bool:
    """Whether a file option (``--csv``, ``--curves``) names standard output."""
    return any(str(getattr(args, name, None)) in _STDOUT_NAMES for name in ("csv", "curves"))


def _without_mujoco_gl() -> None:
    """No OpenGL context for MuJoCo in this process nor in the workers it spawns (they inherit the environment).

    ``import mujoco`` otherwise imports glfw, which probes its library in a child ``python -c``: 60-80 ms at
    every start, and a worker ended while it starts (a pool restarted after a crash) left that child writing a
    BrokenPipeError traceback onto the sweep's terminal.  mjsnap never renders with MuJoCo's GL; ``mjsnap view``
    imports glfw itself through ``mujoco.viewer``, which this does not touch.  A user's own setting wins."""

    os.environ.setdefault("MUJOCO_GL", "disable")


def main(argv: Sequence[str] | None = None, out: TextIO | None = None) -> int:
    _without_mujoco_gl()
    out = out or sys.stdout
    parser = build_parser()
    args = parser.parse_args(_negative_values(sys.argv[1:] if argv is None else list(argv)))
    if out is sys.stdout and _writes_to_stdout(args):
        out = sys.stderr   # the data goes to standard output: the report must not mix into it
    if args.quiet and not args.json:
        out = io.StringIO()   # --quiet: the report is computed (and its files written) but not printed
    with warnings.catch_warnings():
        warnings.showwarning = _one_line_warning
        warnings.simplefilter("ignore" if args.quiet else "always")
        try:
            code = args.handler(args, out)
            out.flush()   # a closed pipe must show here, not in the interpreter's exit flush
            return code
        except BrokenPipeError:
            # the reader closed the pipe (| head): end quietly, as a Unix filter does
            import os

            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            return 0
        except InputError as error:
            print(f"mjsnap {args.command}: error: {error}", file=sys.stderr)
            return 2
        except OutputError as error:
            print(f"mjsnap {args.command}: error: {error}", file=sys.stderr)
            return 1
        except sqlite3.DatabaseError as error:   # past the checks at open (a page damaged after them)
            print(f"mjsnap {args.command}: error: damaged database: {error}", file=sys.stderr)
            return 2
        except OSError as error:   # a write the system refused (full disk, file size limit, ...): the cause, in one line
            print(f"mjsnap {args.command}: error: {_os_error_text(error)}", file=sys.stderr)
            return 1
        except (ImportError, MemoryError) as error:   # out of memory (ulimit -v) while a library loads or works
            print(f"mjsnap {args.command}: error: out of memory, or a library could not load: "
                  f"{str(error).splitlines()[0] if str(error) else type(error).__name__}", file=sys.stderr)
            return 1
        except KeyboardInterrupt:
            print("mjsnap: interrupted", file=sys.stderr)
            return 130
        except Interrupted as stopped:
            print(f"mjsnap {args.command}: {stopped}", file=sys.stderr)
            return 130
