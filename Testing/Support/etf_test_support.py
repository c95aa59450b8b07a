"""The checks and arguments every vtketf Python test shares: the Python side of
etfTestCheck.h and etfTestArguments.h.

A failed check prints "FAILED: <what>" and is counted; exit_code() prints the
count and turns it into the process exit code (non-zero on any failure), so a
test ends with ``sys.exit(exit_code())``. The arguments are the vtkTesting
ones vtketf_add_python_tests passes (-D data, -V baselines, -T temporary).

vtketf_add_python_tests (CMake/vtketfTesting.cmake) puts this folder on the
test's PYTHONPATH; to run a test by hand, add Testing/Support to PYTHONPATH
next to the build tree's vtketf package.
"""
import os
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkCommand

# What failed, in order: one entry per failed check.
FAILURES = []

_echo_passing_checks = False


def echo_passing_checks(on=True):
    """Print "ok   <what>" for each check that passes too (a full list in the log)."""
    global _echo_passing_checks
    _echo_passing_checks = on


def check(condition, what):
    """Counts and prints a failed check; returns whether it passed."""
    ok = bool(condition)
    if not ok:
        FAILURES.append(what)
        print("FAILED: " + what)
    elif _echo_passing_checks:
        print("ok   " + what)
    return ok


def exit_code():
    """0 when every check passed, else 1; prints which (as ETF_TEST_RESULT())."""
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    print("all checks passed")
    return 0


def raises(error, call):
    """Whether call() raises error."""
    try:
        call()
    except error:
        return True
    return False


def undocumented_methods(cls):
    """Public methods of cls itself whose docstring is only the signature.
    NewInstance and SafeDownCast come from vtkTypeMacro, as in every VTK class."""
    missing = []
    for name, member in sorted(vars(cls).items()):
        if name.startswith("_") or not callable(member) or isinstance(member, type):
            continue
        if name in ("NewInstance", "SafeDownCast"):
            continue
        parts = (member.__doc__ or "").split("\n\n", 1)
        if len(parts) < 2 or not parts[1].strip():
            missing.append(name)
    return missing


class ErrorCounter:
    """Counts the ErrorEvents obj invokes (vtkErrorMacro), from construction on."""

    def __init__(self, obj):
        self.count = 0
        obj.AddObserver(vtkCommand.ErrorEvent, self)

    def __call__(self, caller, event):
        self.count += 1


def argument(flag, fallback):
    """The value after flag on the command line, or fallback."""
    args = sys.argv[1:]
    for i, arg in enumerate(args[:-1]):
        if arg == flag:
            return args[i + 1]
    return fallback


def data_dir():
    """-D: the shipped volumes (default: the repository's Data folder)."""
    here = os.path.dirname(os.path.abspath(__file__))
    return argument("-D", os.path.join(here, "..", "..", "Data"))


def temp_dir():
    """-T: where a test may write (default: the system's temporary folder)."""
    return argument("-T", tempfile.gettempdir())
