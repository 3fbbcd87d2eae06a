#!/usr/bin/env python3
"""Hypervolume of `fopid-tune tune` fronts over seeds, per setting and problem, against the best
known front of each problem.

Hypervolume: area dominated in the (wgc_rad_s, pm_deg) plane, both maximised, reference (0, 0),
computed here from pareto.csv (exact 2-D sweep), so the table does not rely on the tool's own
figure. Best known: the union of every front this script produced, long runs included
(pop 1000 x 600 generations of gamultiobj Cr 0.2 with an archive of 2000 and 100 refinement
rounds, and of the canonical operators), reduced to its non-dominated points.

pagmo2 at the same budget (--pagmo build/release/bin/bench_pagmo_compare): the comparison
benchmark's BM_Avr rows (exact FOPID, pop 200 x 150 generations, seeds 1..10, final populations),
listed under the FOPID table as min and median over the seeds against the same best known.

Best known at the archive's size: the best known front reduced to 200 members (the default
archive) by greedy removal of the member of smallest exclusive hypervolume, a lower bound of the
area any front of 200 members can hold of it. The gap between the two best-known figures is what
the archive's size costs, whatever the search; the last column measures the search alone.

Usage: seed_table.py --tune build/release/bin/fopid-tune --out DIR [--seeds 10] [--first-seed 1]
                     [--threads 2] [--pagmo build/release/bin/bench_pagmo_compare] [--defaults-only]
--first-seed S runs seeds S .. S + seeds - 1: a check on seeds the defaults were not chosen on;
--defaults-only leaves out the paper rows (their union then does not enter the best known).
Writes DIR/seed_table.md and DIR/seed_table.json; runs live under DIR/runs.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

PROBLEMS = {
    "FOPID": [],
    "PID": ["--controller", "pid"],
    "FOPID deployed (float32, 1 ms, noise cap 1000)": [
        "--approx", "discrete", "--realization", "float32", "--ts", "1e-3", "--max-noise-gain", "1000",
        "--band", "0.01,100"],
}
SETTINGS = {
    "defaults": [],
    "paper (gamultiobj, Cr 0.8)": ["--preset", "paper"],
    "paper, Cr 0.2": ["--preset", "paper", "--cr", "0.2"],
    "paper, canonical (SBX + PM)": ["--preset", "paper", "--operators", "canonical"],
}
LONG = {
    "long gamultiobj Cr 0.2 + refinement": ["--operators", "gamultiobj", "--pop", "1000", "--gen", "600", "--cr", "0.2",
                                            "--archive", "2000", "--refine", "100"],
    "long canonical": ["--preset", "paper", "--operators", "canonical", "--pop", "1000", "--gen", "600",
                       "--archive", "2000"],
}


def front(path):
    # pareto.csv opens with '#' comment lines (the deployment profile and the front's origin).
    with open(path) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        return [(float(r["wgc_rad_s"]), float(r["pm_deg"])) for r in rows]


def nondominated(points):
    pts = sorted(set(points), key=lambda p: (-p[0], -p[1]))
    out, best_pm = [], float("-inf")
    for w, pm in pts:
        if pm > best_pm:
            out.append((w, pm))
            best_pm = pm
    return out


def hypervolume(points):
    # Ascending wgc (then descending PM): the strip from the previous point's wgc to this one's is
    # covered up to the best PM among this and every later (higher-wgc) point.
    area = 0.0
    pts = sorted(p for p in nondominated(points) if p[0] > 0 and p[1] > 0)
    prev_w = 0.0
    for i, (w, pm) in enumerate(pts):
        area += (w - prev_w) * max(p[1] for p in pts[i:])
        prev_w = w
    return area


def reduced_hypervolume(points, n):
    # Greedy: drop the member whose exclusive area, (w_i - w_{i-1}) (pm_i - pm_{i+1}) along ascending
    # wgc with w_0 = 0 and pm_{k+1} = 0 at the ends, is smallest, until n remain.
    pts = sorted(p for p in nondominated(points) if p[0] > 0 and p[1] > 0)
    while len(pts) > n:
        def share(i):
            left = pts[i - 1][0] if i > 0 else 0.0
            below = pts[i + 1][1] if i + 1 < len(pts) else 0.0
            return (pts[i][0] - left) * (pts[i][1] - below)
        del pts[min(range(len(pts)), key=share)]
    return hypervolume(pts)


def run(tune, out, args, threads):
    if not os.path.exists(os.path.join(out, "pareto.csv")):
        cmd = [tune, "tune", "--threads", str(threads), "--quiet", "--out", out] + args
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return front(os.path.join(out, "pareto.csv"))


def pagmo_rows(bench):
    # The comparison benchmark's AVR rows: label -> (min, median) hypervolume over its 10 seeds.
    out = subprocess.run([bench, "--benchmark_filter=BM_Avr", "--benchmark_format=json"], check=True,
                         capture_output=True, text=True).stdout
    return {b["label"]: (b["min_hv"], b["median_hv"]) for b in json.loads(out)["benchmarks"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tune", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--no-long", action="store_true", help="skip the long runs (best known = union of the rest)")
    ap.add_argument("--defaults-only", action="store_true",
                    help="only the defaults row of each problem (a check on more seeds; the paper rows are not run)")
    ap.add_argument("--pagmo", help="bench_pagmo_compare binary: adds pagmo2's nsga2 and moead (exact FOPID)")
    a = ap.parse_args()
    os.makedirs(os.path.join(a.out, "runs"), exist_ok=True)
    result = {}
    for pname, pargs in PROBLEMS.items():
        tag = "".join(c for c in pname.split(" (")[0] if c.isalnum())
        union = []
        rows = {}
        for sname, sargs in SETTINGS.items():
            if a.defaults_only and sname != "defaults":
                continue
            stag = "".join(c for c in sname if c.isalnum())
            hvs = []
            for seed in range(a.first_seed, a.first_seed + a.seeds):
                f = run(a.tune, os.path.join(a.out, "runs", f"{tag}_{stag}_{seed}"), pargs + sargs + ["--seed", str(seed)],
                        a.threads)
                union += f
                hvs.append(hypervolume(f))
            rows[sname] = hvs
            print(pname, sname, [round(h) for h in hvs], file=sys.stderr)
        long_hv = {}
        if not a.no_long:
            for lname, largs in LONG.items():
                ltag = "".join(c for c in lname if c.isalnum())
                f = run(a.tune, os.path.join(a.out, "runs", f"{tag}_{ltag}"), pargs + largs + ["--seed", "1"], a.threads)
                union += f
                long_hv[lname] = hypervolume(f)
        best = hypervolume(union)
        result[pname] = {"best_known": best, "best_known_200": reduced_hypervolume(union, 200), "long_runs": long_hv,
                         "settings": rows}
        if a.pagmo and pname == "FOPID":
            result[pname]["pagmo_compare"] = pagmo_rows(a.pagmo)
    with open(os.path.join(a.out, "seed_table.json"), "w") as f:
        json.dump(result, f, indent=2)
    md = []
    for pname, r in result.items():
        md.append(f"**{pname}**: best known {r['best_known']:,.0f} rad/s*deg"
                  f" ({r['best_known_200']:,.0f} in its best 200 members)"
                  + "".join(f"; {k} {v:,.0f}" for k, v in r["long_runs"].items()))
        md.append("")
        md.append(f"| settings | seeds {a.first_seed}..{a.first_seed + a.seeds - 1} | min | min / best known | "
                  "min / best 200 of it |")
        md.append("|---|---|---|---|---|")
        for sname, hvs in r["settings"].items():
            md.append(f"| {sname} | {', '.join(f'{h:,.0f}' for h in hvs)} | {min(hvs):,.0f} | "
                      f"{100 * min(hvs) / r['best_known']:.1f} % | {100 * min(hvs) / r['best_known_200']:.1f} % |")
        md.append("")
        if "pagmo_compare" in r:
            md.append("| comparison benchmark (BM_Avr, pop 200 x 150) | median | min | min / best known |")
            md.append("|---|---|---|---|")
            for label, (lo, med) in r["pagmo_compare"].items():
                md.append(f"| {label} | {med:,.0f} | {lo:,.0f} | {100 * lo / r['best_known']:.1f} % |")
            md.append("")
    with open(os.path.join(a.out, "seed_table.md"), "w") as f:
        f.write("\n".join(md))
    print("\n".join(md))


if __name__ == "__main__":
    main()
