#!/usr/bin/python3
"""Meshes every surface of the shared corpus with default options and prints
one markdown row per file: tets, seconds, % Stage 1, fallbacks used, min
dihedral and mean η, certified or not. Optionally writes a CSV.

    /usr/bin/python3 bench/corpus_table.py --tetfront build/tetfront \
        [--data ../shared/data] [--folders surfaces nasty] [--timeout 60] [--jobs 1] [--csv F]

Each run is `tetfront mesh IN -o OUT.mesh --quiet --report R.json`, killed
after --timeout seconds (a row then says "timeout"); --jobs runs that many
files at once (each tetfront run is single-threaded). Exits 1 unless every
file converged, was certified and finished within the timeout.
Plain Python 3 standard library.
"""
import argparse
import concurrent.futures
import csv
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
COLUMNS = ["file", "tets", "seconds", "stage1_pct", "fallbacks", "min_dihedral", "mean_eta",
           "h_range", "result"]
HEADER = ["file", "tets", "s", "% Stage 1", "fallbacks", "min dihedral °", "mean η",
          "size field h", "result"]


def fallbacks(report):
    used = []
    for key, name in (("restarts", "restarts"), ("star_fills", "star fills"),
                      ("retreats", "retreats"), ("steiner_fills", "Steiner fills")):
        if report.get(key):
            used.append(f"{report[key]} {name}")
    return ", ".join(used) or "none"


def mesh_one(tetfront, surface, tmp, timeout):
    out, report = tmp / "out.mesh", tmp / "report.json"
    for f in (out, report):
        f.unlink(missing_ok=True)
    start = time.monotonic()
    try:
        p = subprocess.run([str(tetfront), "mesh", str(surface), "-o", str(out), "--quiet",
                            "--report", str(report)], capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"file": surface.name, "seconds": f">{timeout:g}", "result": "timeout"}
    seconds = time.monotonic() - start
    row = {"file": surface.name, "seconds": f"{seconds:.1f}"}
    if not report.exists():
        last = (p.stderr.strip().splitlines() or ["no message"])[-1]
        row["result"] = f"exit {p.returncode}: {last[:80]}"
        return row
    r = json.loads(report.read_text())
    generated = r["stage1_tets"] + r["stage2_tets"]
    row.update({
        "tets": r["tets"],
        "stage1_pct": f"{100.0 * r['stage1_tets'] / max(generated, 1):.1f}",
        "fallbacks": fallbacks(r),
        "min_dihedral": f"{r['dihedral']['min']:.1f}",
        "mean_eta": f"{r['eta']['mean']:.3f}",
        "result": "certified" if p.returncode == 0 and r.get("certified") else
                  f"exit {p.returncode} ({r.get('status', '?')})",
    })
    f = r["size_field"]
    row["h_range"] = (f"graded {f['h_min']:.3g}..{f['h_max']:.3g}" if f["mode"] == "graded"
                      else f"uniform {f['h_min']:.3g}")
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tetfront", default=str(REPO / "build" / "tetfront"))
    ap.add_argument("--data", default=str(REPO.parent / "shared" / "data"))
    ap.add_argument("--folders", nargs="+", default=["surfaces", "nasty"])
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--csv")
    args = ap.parse_args()
    files = [f for folder in args.folders for f in sorted((Path(args.data) / folder).glob("*.off"))]
    if not files:
        sys.exit(f"corpus_table: no .off files under {args.data}/{{{','.join(args.folders)}}}")
    print("| " + " | ".join(HEADER) + " |")
    print("|" + "---|" * len(HEADER))

    def run(k):
        with tempfile.TemporaryDirectory() as tmp:
            row = mesh_one(args.tetfront, files[k], Path(tmp), args.timeout)
        row["file"] = f"{files[k].parent.name}/{files[k].name}"
        return row

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(args.jobs, 1)) as pool:
        rows = list(pool.map(run, range(len(files))))  # in file order
    for row in rows:
        print("| " + " | ".join(str(row.get(c, "")) for c in COLUMNS) + " |", flush=True)
    if args.csv:
        with open(args.csv, "w", newline="") as out:
            w = csv.DictWriter(out, fieldnames=COLUMNS)
            w.writeheader()
            w.writerows(rows)
    ok = sum(r["result"] == "certified" for r in rows)
    print(f"\n{ok}/{len(rows)} certified within {args.timeout:g} s")
    sys.exit(0 if ok == len(rows) else 1)


if __name__ == "__main__":
    main()
