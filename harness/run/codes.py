"""The external codes: where they are, which version, and how a run is launched and watched.

A code that is missing, exits non-zero or leaves no output raises :class:`CodeError` carrying the
tail of its log; the caller records nothing as a result.
"""
from __future__ import annotations

import functools
import numbers
import os
import re
import shutil
import subprocess
import sys
import time
from contextlib import contextmanager
from dataclasses import dataclass

from ..io import REPO

YADE_SCRIPTS = os.path.join(REPO, "yade_scripts")
LIGGGHTS_DECKS = os.path.join(REPO, "liggghts_decks")
LAMMPS_DECKS = os.path.join(REPO, "lammps_decks")
CODES = ("yade", "liggghts", "lammps")
# how reports and figures name the codes, and the bonded runs' connector implementations
NAMES = {"yade": "YADE", "liggghts": "LIGGGHTS", "lammps": "LAMMPS"}
CONNECTOR_NAMES = {"yade": "YADE", "plugin": "LAMMPS plugin", "bpm": "LAMMPS bpm",
                   "bond_gran": "LIGGGHTS"}
LOG_TAIL_LINES = 25
# MPI launchers: Debian's LIGGGHTS is built on Debian's Open MPI, the PyPI lmp on the MPICH
# of its wheel (next to this interpreter); each needs its own mpirun
MPIRUN = {"liggghts": "/usr/bin/mpirun", "liggghts-ff": "/usr/bin/mpirun", "lammps": "mpiexec"}
NP_ENV = "DEM_NP"   # what `NP=N make ...` sets: ranks (LIGGGHTS, LAMMPS) or threads (YADE)


class CodeError(RuntimeError):
    def __init__(self, code: str, what: str, log: str = ""):
        tail = "\n".join(log.strip().splitlines()[-LOG_TAIL_LINES:])
        super().__init__(f"{code}: {what}" + (f"\n--- last lines of the {code} log ---\n{tail}"
                                               if tail else ""))
        self.code, self.what, self.log_tail = code, what, tail


# LIGGGHTS_Flexible_Fibers (bond_style gran), built by install.sh (liggghts_fork/build.sh): the
# bonded grains' LIGGGHTS; Debian's liggghts stays the rigid grains'. Internal code name.
LIGGGHTS_FF = "liggghts-ff"
LIGGGHTS_FF_BINARY = os.environ.get("DEM_LIGGGHTS_FF",
                                    os.path.join(REPO, ".venv", "liggghts_ff", "lmp_auto"))


def executable(code: str) -> str:
    if code == LIGGGHTS_FF:
        if not os.access(LIGGGHTS_FF_BINARY, os.X_OK):
            raise CodeError("liggghts", f"LIGGGHTS with the bond package ({LIGGGHTS_FF_BINARY})"
                            " is not built: run ./install.sh (liggghts_fork/build.sh)")
        return LIGGGHTS_FF_BINARY
    name = {"yade": "yade", "liggghts": "liggghts", "lammps": "lmp"}[code]
    # lmp comes from the PyPI wheel, installed next to this interpreter
    here = os.path.join(os.path.dirname(sys.executable), name)
    path = here if os.path.exists(here) else shutil.which(name)
    if not path:
        raise CodeError(code, f"executable {name!r} not found (run `make install`)")
    return path


def ranks(value=None) -> int:
    """the ranks (threads for YADE) an impact run uses: ``value``, else $DEM_NP, else 1;
    refused (before anything runs) unless a whole number from 1 to the cores here"""
    raw = os.environ.get(NP_ENV, "1") if value is None else value
    try:
        n = int(str(raw))
    except ValueError:
        n = 0
    cores = os.cpu_count() or 1
    if not 1 <= n <= cores:
        from ..model.params import ParameterError
        raise ParameterError(f"NP ({NP_ENV}) = {raw!r}: the ranks of a run must be a whole "
                             f"number from 1 to the {cores} cores of this machine")
    return n


def mpi_prefix(code: str, n: int) -> list:
    """the launcher in front of a LIGGGHTS or LAMMPS command line for n ranks ([] for 1)"""
    if n == 1:
        return []
    if code not in MPIRUN:
        raise ValueError(f"{code} runs threads, not MPI ranks")
    exe = MPIRUN[code]
    if code == "lammps":
        exe = os.path.join(os.path.dirname(sys.executable), exe)
    if not os.path.exists(exe):
        raise CodeError(code, f"{exe} not found: MPI runs need it (run `make install`)")
    cmd = [exe, "-np", str(n)]
    if code != "lammps" and hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.append("--allow-run-as-root")   # Open MPI refuses root otherwise (CI runs as root)
    return cmd


def env_for(code: str) -> dict:
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = env.get("OMP_NUM_THREADS", "1")
    env["OMP_WAIT_POLICY"] = "PASSIVE"
    if code == "yade":
        # YADE runs on Debian's own python3: keep the harness' virtual environment out of it
        for k in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV"):
            env.pop(k, None)
    if code == "lammps":
        lib = os.path.join(os.path.dirname(os.path.dirname(sys.executable)), "lib")
        env["LD_LIBRARY_PATH"] = lib + os.pathsep + env.get("LD_LIBRARY_PATH", "")
    return env


@functools.lru_cache(maxsize=None)
def machine() -> str:
    """the CPU, core count, memory and kernel a run is made on: part of its provenance (a
    rigid-grain realisation is bit for bit only on the same CPU model, docs/code-facts.md)"""
    import platform
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if "model name" in line)
    except (OSError, StopIteration):
        pass
    mem = ""
    try:
        with open("/proc/meminfo") as f:
            kb = int(next(line.split()[1] for line in f if line.startswith("MemTotal")))
        mem = f", {kb / 2 ** 20:.0f} GiB"
    except (OSError, StopIteration, ValueError):
        pass
    return f"{cpu}, {os.cpu_count()} cores{mem}, {platform.system()} {platform.release()}"


@functools.lru_cache(maxsize=None)
def version(code: str) -> str:
    exe = executable(code)
    if code == "yade":
        out = _capture([exe, "--version"], code)
        m = re.search(r"Yade version:\s*(\S+)", out)
        return "Yade " + (m.group(1) if m else out.strip())
    if code in ("liggghts", LIGGGHTS_FF):
        out = _capture([exe, "-in", "/dev/null", "-log", "none"], code)
        m = re.search(r"\(Version ([^,)]+)", out)
        return m.group(1) if m else out.strip().splitlines()[0]
    out = _capture([exe, "-h"], code)
    m = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.+)", out)
    return "LAMMPS " + (m.group(1).strip() if m else "unknown")


def _capture(cmd, code) -> str:
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       errors="replace", env=env_for(code), stdin=subprocess.DEVNULL, timeout=120)
    return p.stdout


def var_args(values: dict) -> list:
    """``-var name value`` arguments; numbers (numpy's too) as the shortest exact text."""
    out = []
    for k, v in values.items():
        if isinstance(v, numbers.Integral) and not isinstance(v, bool):
            text = str(int(v))
        elif isinstance(v, numbers.Real) and not isinstance(v, bool):
            text = repr(float(v))
        else:
            text = str(v)
        out += ["-var", k, text]
    return out


@dataclass
class RunResult:
    log: str
    wall_s: float
    cpu_s: float = float("nan")        # user + system time of the code's process
    max_rss_mb: float = float("nan")   # its peak resident memory
    binary: str = ""                   # the executable that ran


def _run_measured(cmd, *, cwd, env, timeout):
    """run cmd to the end, its output merged; returns (returncode, output, rusage) with the
    child's own resource usage (os.wait4), or raises subprocess.TimeoutExpired."""
    import threading
    p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         stdin=subprocess.DEVNULL, env=env)
    killed = threading.Event()

    def kill():
        killed.set()
        p.kill()
    timer = threading.Timer(timeout, kill)
    timer.start()
    try:
        out = p.stdout.read().decode(errors="replace")
        _, status, ru = os.wait4(p.pid, 0)
    finally:
        timer.cancel()
        p.stdout.close()
    p.returncode = os.waitstatus_to_exitcode(status)
    if killed.is_set():
        raise subprocess.TimeoutExpired(cmd, timeout, output=out)
    return p.returncode, out, ru


_INDEX = re.compile(r"^\s*variable\s+(\w+)\s+index\s", re.M)
_INCLUDE = re.compile(r"^\s*include\s+\$\{deck_dir\}/(\S+)", re.M)


def deck_defaults(deck: str, deck_dir: str) -> set:
    """the variables a deck (and what it includes from ${deck_dir}) gives hand-run defaults
    (`variable X index ...`), the decomposition's procs_* aside"""
    names, todo, seen = set(), [deck], set()
    while todo:
        path = todo.pop()
        if path in seen or not os.path.exists(path):
            continue
        seen.add(path)
        text = open(path).read()
        names |= set(_INDEX.findall(text))
        todo += [os.path.join(deck_dir, f) for f in _INCLUDE.findall(text)]
    return {n for n in names if not n.startswith("procs_")}


def check_deck_defaults(args) -> None:
    """a harness run passes every variable its deck has a hand-run default for, so that no
    default enters a result (nor the result's key: scene_text)"""
    args = list(args)
    given = {args[i + 1]: args[i + 2] for i, a in enumerate(args[:-2]) if a == "-var"}
    if "-in" not in args or "deck_dir" not in given:
        return
    missing = deck_defaults(args[args.index("-in") + 1], given["deck_dir"]) - set(given)
    if missing:
        raise ValueError(f"deck {args[args.index('-in') + 1]}: the harness does not pass "
                         f"{', '.join(sorted(missing))}; a hand-run default would enter the "
                         f"result")


def dump_blocks(path: str):
    """(step, rows) of each block of a LAMMPS/LIGGGHTS dump (local or custom), rows as lists of
    floats; none when it was never written (nothing to log)"""
    if not os.path.exists(path):
        return
    with open(path) as f:
        text = f.read()
    for block in text.split("ITEM: TIMESTEP\n")[1:]:
        lines = block.splitlines()
        head = next(k for k, x in enumerate(lines) if x.startswith(("ITEM: ENTRIES",
                                                                      "ITEM: ATOMS")))
        yield int(lines[0]), [[float(v) for v in x.split()] for x in lines[head + 1:]
                              if x.strip()]


def dump_local_rows(path: str) -> list:
    """the rows (lists of floats) of every block of a `dump local` file; [] when it was never
    written (nothing to log)"""
    return [r for _, rows in dump_blocks(path) for r in rows]


class Captured(Exception):
    """raised by run() inside capture(): the code's inputs are kept, nothing ran"""

    def __init__(self, code: str, args: list, files: str):
        super().__init__(f"{code} not run: its inputs are in {files}")
        self.code, self.args, self.files = code, args, files


_CAPTURE = []


@contextmanager
def capture(dest: str):
    """inside: the next code launched is not run; its arguments and the files of its work
    folder (copied to dest) come back as a Captured exception (hand-run defaults)"""
    _CAPTURE.append(dest)
    try:
        yield
    finally:
        _CAPTURE.pop()


def run(code: str, args, *, cwd: str, log_path: str, timeout: float = 3600,
        np: int = 1) -> RunResult:
    """run one code, log to ``log_path``; raise CodeError on a missing code, crash or timeout.
    np > 1: LIGGGHTS and LAMMPS under mpirun with np ranks, YADE with np threads (-j); the
    CPU time is then that of every rank (the launcher's reaped children)."""
    if code != "yade":
        check_deck_defaults(args)
    if _CAPTURE:
        shutil.copytree(cwd, _CAPTURE[-1], dirs_exist_ok=True)
        raise Captured(code, list(args), _CAPTURE[-1])
    if code == "yade" and np > 1:
        args = ["-j", str(np)] + list(args)
    exe = executable(code)
    cmd = (mpi_prefix(code, np) if code != "yade" else []) + [exe] + list(args)
    if code in ("liggghts", LIGGGHTS_FF) and shutil.which("stdbuf"):
        # line-buffered: LIGGGHTS' error line is otherwise lost in the buffer when it aborts
        cmd = ["stdbuf", "-oL"] + cmd
    env = env_for(code)
    if code == "yade" and np > 1:
        env["OMP_NUM_THREADS"] = str(np)
    t0 = time.perf_counter()
    try:
        rc, out, ru = _run_measured(cmd, cwd=cwd, env=env, timeout=timeout)
    except subprocess.TimeoutExpired as exc:
        raise CodeError(code, f"timed out after {timeout:.0f} s: {' '.join(cmd)}",
                        exc.output or "")
    wall = time.perf_counter() - t0
    with open(log_path, "w") as f:
        f.write(out)
    failed = rc != 0 or re.search(r"^ERROR", out, re.M) or (
        code == "yade" and "Traceback (most recent call last)" in out)
    if failed:
        raise CodeError(code, f"exited with status {rc}: {' '.join(cmd)}", out)
    # ru_maxrss is in KiB on Linux
    return RunResult(out, wall, ru.ru_utime + ru.ru_stime, ru.ru_maxrss / 1024.0, exe)


# what a scene file's key reads: its commands, not its comments (a YADE script's module
# docstring is one), blank lines or indentation, nor the lines that say how a run is executed
# (the domain decomposition) or what a hand run uses (`variable X index ...` defaults and the
# include of a defaults file: the harness passes every such variable itself,
# codes.check_deck_defaults)
DECK_COMMENT = re.compile(r"""\s*#(?=(?:[^"]*"[^"]*")*[^"]*$).*$""")
NOT_PHYSICS = re.compile(r"^(processors\s|variable\s+\w+\s+index\s|include\s+\S*defaults/)")
PY_COMMENT = re.compile(r"^\s*#")
# C++: // and /* */ comments, outside string and character literals
CPP_TOKEN = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\])*"|\'(?:\\.|[^\'\\])*\'', re.S)


def _py_docstring_lines(text: str) -> range:
    """the line indices of a Python file's module docstring"""
    import ast
    body = ast.parse(text).body
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
            and isinstance(body[0].value.value, str):
        return range(body[0].lineno - 1, body[0].end_lineno)
    return range(0)


def _cpp_code(text: str) -> str:
    return CPP_TOKEN.sub(lambda m: m.group(0) if m.group(0)[0] in "\"'" else " ", text)


def scene_text(path: str) -> str:
    """the part of a deck, YADE script or the LAMMPS plugin's C++ that determines a result
    (see above)"""
    text = open(path).read()
    if path.endswith((".cpp", ".h")):
        text = _cpp_code(text)
    skip = _py_docstring_lines(text) if path.endswith(".py") else range(0)
    out = []
    for k, line in enumerate(text.splitlines()):
        if path.endswith(".py"):
            line = "" if k in skip or PY_COMMENT.match(line) else line.rstrip()
        elif path.endswith((".cpp", ".h")):
            line = " ".join(line.split())
        else:
            line = " ".join(DECK_COMMENT.sub("", line).split())
            line = "" if NOT_PHYSICS.match(line) else line
        if line:
            out.append(line)
    return "\n".join(out) + "\n"
