#!/usr/bin/env python3
"""Every numeric option of every fopid-tune subcommand at the edges of the number line.

The options are read from each subcommand's --help (CLI11 prints INT, UINT or FLOAT after the
flag), so an option added later is covered without editing this file; the comma-separated number
lists (--gains, --band, --limits, --bounds, ...) get the edge value in their first place. Each
value must end within TIMEOUT_S seconds with exit 0 or 2; on exit 2 nothing is on stdout, the
reason is on stderr, and the output path the command was given does not exist afterwards.

usage: check_edge_values.py BIN_DIR WORK_DIR
"""
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys

TIMEOUT_S = 30
EDGES = ["-1", "0", "-0", "4.9e-324", "1e308", "-1e308", "1e309", "inf", "nan",
         "9223372036854775808", "18446744073709551616", "9" * (100 * 1024)]

# A quick, valid run of each subcommand; OUT is the path it writes.
BASE = {
    "evaluate": ["--controller", "pid", "--gains", "1,0.3,0.2", "-o", "OUT"],
    "tune": ["--controller", "pid", "--pop", "8", "--gen", "1", "--elite", "2", "--refine", "0", "--archive", "0",
             "--no-corners", "--threads", "1", "--quiet", "--out", "OUT"],
    "study": ["--controller", "pid", "--rng", "henon", "--cr", "0.8", "--seeds", "2", "--pop", "8", "--gen", "1",
              "--elite", "2", "--threads", "1", "--quiet", "--out", "OUT"],
    "emit": ["--controller", "pid", "--gains", "1,0.3,0.2", "--name", "edge", "--out", "OUT"],
    "simulate": ["--controller", "pid", "--gains", "1,0.3,0.2", "--duration", "0.2", "--out", "OUT"],
}
# Lists of numbers: where the edge value goes.
LISTS = {"--gains": "{},0.3,0.2", "--band": "{},100", "--limits": "{},5", "--field-limits": "{},5",
         "--bounds": "0,{},0,10,0,10", "--refine-sigma": "{},0.002", "--cr": "{}", "--step": "0.1:{}"}


def numeric_options(binary, sub):
    text = subprocess.run([binary, sub, "--help"], capture_output=True, text=True, timeout=TIMEOUT_S).stdout
    found = []
    for m in re.finditer(r"^\s+(?:-\w,)?(--[\w-]+)(?:,!--[\w-]+)?\s+(\S+)", text, re.M):
        flag, kind = m.group(1), m.group(2)
        if re.match(r"(UINT|INT|FLOAT)\b", kind):
            found.append((flag, "{}"))
        elif flag in LISTS and kind.startswith("TEXT"):
            found.append((flag, LISTS[flag]))
    return found


def with_option(base, flag, value):
    args, i = [], 0
    while i < len(base):  # the base's own value of this flag gives way
        if base[i] == flag:
            i += 2
            continue
        args.append(base[i])
        i += 1
    return args + [flag, value]


def one_case(binary, work, sub, flag, pattern, edge, n):
    out = os.path.join(work, f"{sub}{n}", "out")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    args = [a.replace("OUT", out) for a in with_option(BASE[sub], flag, pattern.format(edge))]
    shown = f"{sub} {flag} {pattern.format(edge if len(edge) < 30 else '9...(100 kB)')}"
    try:
        r = subprocess.run([binary, sub] + args, capture_output=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return f"{shown}: did not end within {TIMEOUT_S} s"
    problems = []
    if r.returncode not in (0, 2):
        problems.append(f"exit {r.returncode}: {r.stderr.decode(errors='replace')[-300:]}")
    if r.returncode == 2:
        if r.stdout:
            problems.append(f"exit 2 but stdout: {r.stdout[:200]!r}")
        if not r.stderr.strip():
            problems.append("exit 2 without a message")
        if os.path.exists(out):
            problems.append(f"exit 2 but {out} was created")
    shutil.rmtree(os.path.dirname(out), ignore_errors=True)
    return f"{shown}: " + "; ".join(problems) if problems else None


def main():
    bin_dir, work = sys.argv[1], sys.argv[2]
    binary = os.path.join(bin_dir, "fopid-tune")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    cases = []
    for sub in BASE:
        opts = numeric_options(binary, sub)
        if len(opts) < 3:
            print(f"{sub}: only {len(opts)} numeric options found in --help; the parser is out of date")
            return 1
        print(f"{sub}: {len(opts)} numeric options: {' '.join(f for f, _ in opts)}")
        cases += [(sub, f, p, e) for f, p in opts for e in EDGES]
    failures = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        for res in pool.map(lambda ic: one_case(binary, work, *ic[1], ic[0]), enumerate(cases)):
            if res:
                failures.append(res)
    print(f"{len(cases)} runs, {len(failures)} failures")
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
