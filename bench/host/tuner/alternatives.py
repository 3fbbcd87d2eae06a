#!/usr/bin/env python3
"""The default preset against single changes to it: worst and median hypervolume over seeds, as a
share of the best known front of each problem, for the settings host/tune/README.md lists as
measured and not adopted.

The problems, the runs and the hypervolume are seed_table.py's (same directory); the best known
fronts come from a seed table's JSON (seed_table.py --out DIR writes DIR/seed_table.json), so both
tables divide by the same figure. Each row is `tune` with the default preset plus the listed flags,
every other flag left to the preset; the evaluations column is the most any seed's run.json
records (a row that changes --pop, --gen or --refine keeps within the paper's 200 x 150).

Usage: alternatives.py --tune build/release/bin/fopid-tune --seed-table DIR/seed_table.json --out DIR2
                       [--seeds 10] [--threads 2]
Writes DIR2/alternatives.md; runs live under DIR2/runs (a run already there is reused).
"""
import argparse
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seed_table  # noqa: E402

FOPID = "FOPID"
PID = "PID"
DEPLOYED = "FOPID deployed (float32, 1 ms, noise cap 1000)"

# (problem, flags): single changes to the default preset.
ALTERNATIVES = [
    (FOPID, []),
    (FOPID, ["--log-init", "0"]),
    (FOPID, ["--log-init", "0.25"]),
    (FOPID, ["--log-init", "0.75"]),
    (FOPID, ["--refine", "17"]),
    (FOPID, ["--log-init", "0", "--refine", "17"]),
    (FOPID, ["--refine-repair", "0.4"]),
    (FOPID, ["--refine-repair", "0.8"]),
    (FOPID, ["--refine-gaps", "0.3"]),
    (FOPID, ["--refine-gaps", "0.9"]),
    (FOPID, ["--refine-ends", "0.3"]),
    (FOPID, ["--refine-bisect", "0.2"]),
    (FOPID, ["--refine-repair-edge", "0"]),
    (FOPID, ["--refine-relative", "0"]),
    (FOPID, ["--refine-sigma", "0.2,0.002"]),
    (FOPID, ["--gen", "100", "--refine", "64"]),
    (FOPID, ["--pop", "100", "--gen", "258", "--refine", "118"]),
    (FOPID, ["--pop", "300", "--gen", "84", "--refine", "23"]),
    (FOPID, ["--restarts", "2", "--gen", "64"]),
    (FOPID, ["--operators", "canonical", "--gen", "110", "--refine", "39"]),
    (FOPID, ["--rng", "prng"]),
    (PID, []),
    (PID, ["--refine", "17"]),
    (PID, ["--refine-bisect", "0"]),
    (PID, ["--refine-bisect-steps", "6"]),
    (PID, ["--log-init", "0.5"]),
    (PID, ["--refine-gaps", "0.9", "--refine-ends", "0.3"]),
    (DEPLOYED, []),
    (DEPLOYED, ["--gen", "110", "--refine", "17", "--refine-ends", "0.5", "--refine-bisect", "0", "--refine-repair",
                "0", "--log-init", "0"]),
    (DEPLOYED, ["--refine-ends", "0.5", "--refine-bisect", "0", "--refine-repair", "0"]),
    (DEPLOYED, ["--refine-repair", "0", "--refine-bisect", "0.6", "--refine-bisect-steps", "6"]),
    (DEPLOYED, ["--refine-repair", "0", "--refine-bisect", "0.6"]),
    (DEPLOYED, ["--refine-bisect-steps", "6"]),
    (DEPLOYED, ["--refine-repair-edge", "0"]),
    (DEPLOYED, ["--refine-repair", "0.2", "--refine-bisect", "0.4"]),
    (DEPLOYED, ["--refine-repair", "0.4", "--refine-bisect", "0.4"]),
    (DEPLOYED, ["--refine-ends", "0.15"]),
    (DEPLOYED, ["--log-init", "0"]),
    (DEPLOYED, ["--log-init", "0.25"]),
    (DEPLOYED, ["--log-gains", "kp,ki,kd"]),
    (DEPLOYED, ["--log-gains", "kd"]),
    (DEPLOYED, ["--refine-relative", "0.3"]),
    (DEPLOYED, ["--refine-gaps", "0.3"]),
    (DEPLOYED, ["--restarts", "2", "--gen", "20", "--refine", "108"]),
    (DEPLOYED, ["--gen", "110", "--refine", "39"]),
    (DEPLOYED, ["--gen", "80", "--refine", "69"]),
    (DEPLOYED, ["--gen", "60", "--refine", "89"]),
    (DEPLOYED, ["--gen", "20", "--refine", "129"]),
    (DEPLOYED, ["--operators", "gamultiobj", "--gen", "130", "--refine", "38"]),
]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tune", required=True)
    ap.add_argument("--seed-table", required=True, help="seed_table.json of a seed_table.py run")
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    with open(a.seed_table) as f:
        best = {p: r["best_known"] for p, r in json.load(f).items()}
    os.makedirs(os.path.join(a.out, "runs"), exist_ok=True)
    md = [f"| problem | flags added to the defaults | evaluations (most of any seed) | worst of seeds 1..{a.seeds} | "
          "median |", "|---|---|---|---|---|"]
    for problem, flags in ALTERNATIVES:
        tag = "".join(c for c in problem.split(" (")[0] if c.isalnum()) + "_" + \
              ("".join(c for c in "".join(flags) if c.isalnum() or c == ".") or "defaults")
        shares = []
        evaluations = 0
        for seed in range(1, a.seeds + 1):
            out = os.path.join(a.out, "runs", f"{tag}_{seed}")
            front = seed_table.run(a.tune, out, seed_table.PROBLEMS[problem] + flags + ["--seed", str(seed)], a.threads)
            shares.append(100 * seed_table.hypervolume(front) / best[problem])
            with open(os.path.join(out, "run.json")) as f:
                evaluations = max(evaluations, json.load(f)["evaluations"])
        label = f"`{' '.join(flags)}`" if flags else "(defaults)"
        md.append(f"| {problem.split(' (')[0]} | {label} | {evaluations:,} | {min(shares):.1f} % | "
                  f"{statistics.median(shares):.1f} % |")
        print(md[-1], file=sys.stderr, flush=True)
    with open(os.path.join(a.out, "alternatives.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
