#!/usr/bin/python3
"""The optimisation pass, before and after, per input, beside Netgen.

For each input surface it runs `tetfront mesh IN -o OUT.mesh --report R.json
--quiet` (one run: the report holds the generated mesh's quality "before"
and the optimised mesh's "after") and, when Python's netgen module is
importable, bench/peers/netgen_fixed_surface.py with maxh = tetfront's h_E on
the same surface, measured by `tetfront quality --json`. It prints a markdown
table and optionally a CSV. Plain Python 3 standard library.

Default inputs: the unit cubes at h = 1/12, 1/20 and 1/30 (made by
data/make_surfaces.py), data/sphere.off and data/torus.off; --surfaces DIR
adds every .off in DIR (e.g. ../shared/data/surfaces).
Exits 1 if a tetfront run fails, does not converge or is not certified.
"""
import argparse
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
NETGEN_RUNNER = REPO / "bench" / "peers" / "netgen_fixed_surface.py"
PYTHON = "/usr/bin/python3"  # Debian's, which sees python3-netgen

COLUMNS = [
    ("input", "input"), ("tets", "tets"), ("gen_s", "generation s"), ("opt_s", "optimisation s"),
    ("opt_pct", "opt / gen %"), ("eta", "mean η before → after"),
    ("eta_half", "η>0.5 % before → after"), ("dihedral_min", "min dihedral ° before → after"),
    ("below10", "% tets dihedral<10° before → after"), ("certified", "certified"),
    ("netgen", "Netgen: tets, mean η, min dihedral °, % tets<10°"),
]


def run(cmd, timeout):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def cube_inputs(tmp):
    inputs = []
    for k in (12, 20, 30):
        path = tmp / f"cube_h{k}.off"
        run([PYTHON, str(REPO / "data" / "make_surfaces.py"), "cube", "--h", f"1/{k}", "-o",
             str(path)], 120).check_returncode()
        inputs.append(path)
    return inputs + [REPO / "data" / "sphere.off", REPO / "data" / "torus.off"]


def pct_tets_below_10(summary):
    return 100.0 * summary["tets_with_dihedral_below_10_deg"] / max(summary["tets"], 1)


def tetfront_row(tetfront, surface, tmp, timeout):
    out, report = tmp / "out.mesh", tmp / "report.json"
    for f in (out, report):
        f.unlink(missing_ok=True)
    p = run([str(tetfront), "mesh", str(surface), "-o", str(out), "--quiet", "--report",
             str(report)], timeout)
    if not report.exists():
        return None, f"exit {p.returncode}: {p.stderr.strip()[:200]}"
    r = json.loads(report.read_text())
    o, s = r["optimization"], r["seconds"]
    generation = s["stage1"] + s["stage2"]
    row = {"input": surface.name, "tets": r["tets"], "gen_s": f"{generation:.2f}",
           "opt_s": f"{s['optimize']:.2f}", "certified": "yes" if r["certified"] else "NO",
           "size": r["size"], "exit_code": p.returncode}
    if o["ran"]:
        b, a = o["before"], o["after"]
        row.update({
            "opt_pct": f"{100.0 * s['optimize'] / generation:.0f}",
            "eta": f"{b['eta_mean']:.3f} → {a['eta_mean']:.3f}",
            "eta_half": f"{percent(b['eta_frac_above_half'])} → {percent(a['eta_frac_above_half'])}",
            "dihedral_min": f"{b['dihedral_min']:.1f} → {a['dihedral_min']:.1f}",
            "below10": f"{pct_tets_below_10(b):.2f} → {pct_tets_below_10(a):.2f}",
            "worse": a["eta_mean"] < b["eta_mean"] or a["dihedral_min"] < b["dihedral_min"],
        })
    return row, None


def percent(fraction):
    """Two decimals; below 1 at most 99.99, so one poor tet never reads as 100.00."""
    return f"{min(100.0 * fraction, 99.99) if fraction < 1 else 100.0 * fraction:.2f}"


def netgen_cell(tetfront, surface, size, tmp, timeout):
    out = tmp / "netgen.mesh"
    out.unlink(missing_ok=True)
    try:
        p = run([PYTHON, str(NETGEN_RUNNER), str(surface), repr(size), str(out)], timeout)
    except subprocess.TimeoutExpired:
        return f"timeout {timeout} s"
    if p.returncode != 0 or not out.exists():
        return "failed: " + (p.stderr.strip().splitlines() or ["?"])[-1][:80]
    q = json.loads(run([str(tetfront), "quality", str(out), "--json"], timeout).stdout)
    below = 100.0 * q["tets_with_dihedral_below_10_deg"] / max(q["tets"], 1)
    return f"{q['tets']}, {q['eta']['mean']:.3f}, {q['dihedral']['min']:.1f}, {below:.2f}"


def netgen_available():
    return run([PYTHON, "-c", "import netgen.meshing"], 60).returncode == 0


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tetfront", type=Path, default=REPO / "build" / "tetfront")
    parser.add_argument("--surfaces", type=Path, help="also every .off in this folder")
    parser.add_argument("--no-cubes", action="store_true", help="skip the default inputs")
    parser.add_argument("--no-netgen", action="store_true")
    parser.add_argument("--timeout", type=float, default=900, help="seconds per run")
    parser.add_argument("--out-csv", type=Path)
    args = parser.parse_args(argv)
    with_netgen = not args.no_netgen and netgen_available()
    rows, failed = [], False
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        inputs = [] if args.no_cubes else cube_inputs(tmp)
        if args.surfaces:
            inputs += sorted(args.surfaces.glob("*.off"))
        print("| " + " | ".join(h for _, h in COLUMNS) + " |")
        print("|" + "---|" * len(COLUMNS))
        for surface in inputs:
            try:
                row, error = tetfront_row(args.tetfront, surface, tmp, args.timeout)
            except subprocess.TimeoutExpired:
                row, error = None, f"timeout {args.timeout:.0f} s"
            if row is None or row["exit_code"] != 0:
                failed = True
                row = row or {"input": surface.name}
                row["certified"] = error or f"exit {row['exit_code']}"
            if with_netgen and "size" in row:
                row["netgen"] = netgen_cell(args.tetfront, surface, row["size"], tmp, args.timeout)
            rows.append(row)
            print("| " + " | ".join(str(row.get(k, "")) for k, _ in COLUMNS) + " |", flush=True)
    worse = [r["input"] for r in rows if r.get("worse")]
    print(f"\noptimised worse than generated (mean η or min dihedral): {', '.join(worse) or 'none'}")
    if args.out_csv:
        with open(args.out_csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=[k for k, _ in COLUMNS], extrasaction="ignore")
            writer.writeheader()
            writer.writerows(rows)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
