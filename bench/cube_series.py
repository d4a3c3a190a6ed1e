#!/usr/bin/python3
"""Unit-cube series of tetfront: the benchmark of the paper's section 3.1 and
Fig. 7 (CPU time against the number of tets, fitted as t = c N^p log N).

For each h = 1/k it generates the cube surface with data/make_surfaces.py,
runs `tetfront mesh cube.off -o out.mesh --report rep.json --quiet`, reads the
JSON report and prints one markdown table row. Plain Python 3 standard library.
Exits non-zero if any run exits non-zero or does not converge.
"""
import argparse
import csv
import datetime
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
MAKE_SURFACES = REPO / "data" / "make_surfaces.py"
DEFAULT_TETFRONT = REPO / "build" / "tetfront"
DEFAULT_H_LIST = "5,6,7,8,9,10,11,12,13,14,20,30"
REPEAT_BELOW_SECONDS = 10.0  # runs shorter than this are repeated
FIT_MIN_SECONDS = 0.05       # shorter runs are too noisy for the fit
QUALITY_KEYS = ("sigma_min", "rho", "eta")
STAT_KEYS = ("min", "mean", "max", "std", "frac_above_half")
REPORT_STATS = ("edge_length", "volume", "sigma_min", "rho", "eta", "dihedral")

COLUMNS = [  # (CSV key, markdown header)
    ("h", "h"),
    ("triangles", "surface triangles"),
    ("tets", "tets"),
    ("stage1_pct", "% Stage 1"),
    ("seconds", "seconds"),
    ("tets_per_s", "tets/s"),
    ("peak_rss_mb", "peak RSS MB"),
    ("sigma_min", "mean σ_min (frac>0.5)"),
    ("rho", "mean ρ (frac>0.5)"),
    ("eta", "mean η (frac>0.5)"),
    ("dihedral_min", "min dihedral (°)"),
    ("converged", "converged"),
]
CSV_EXTRA = ["k", "vertices", "stage1_tets", "stage2_tets", "stage1_s", "stage2_s",
             "optimize_s", "certify_s", "wall_s", "runs", "exit_code"]


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tetfront", type=Path, default=DEFAULT_TETFRONT,
                        help="tetfront binary (default: %(default)s)")
    parser.add_argument("--h-list", default=DEFAULT_H_LIST,
                        help="comma-separated k, meaning h = 1/k (default: %(default)s)")
    parser.add_argument("--repeat", type=int, default=3,
                        help="runs per h, median taken, when a run takes under %g s"
                        " (default: %%(default)s)" % REPEAT_BELOW_SECONDS)
    parser.add_argument("--out-csv", type=Path, help="write the rows as CSV")
    parser.add_argument("--out-md", type=Path, help="write the markdown report")
    args = parser.parse_args(argv)
    try:
        args.ks = [int(k) for k in args.h_list.split(",")]
    except ValueError:
        parser.error("--h-list must be comma-separated integers k (h = 1/k): %s" % args.h_list)
    if any(k <= 0 for k in args.ks) or args.repeat < 1:
        parser.error("k and --repeat must be positive")
    return args


# ------------------------------------------------------------------ machine

def cpu_model():
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return "unknown"


def machine_lines(tetfront):
    return ["machine: nproc %d, CPU %s" % (len(os.sched_getaffinity(0)), cpu_model()),
            "date: %s" % datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            "tetfront: %s" % tetfront]


# --------------------------------------------------------------------- runs

def make_cube(k, directory):
    """Writes the cube surface with mean edge ~ 1/k; returns (path, triangles)."""
    path = directory / ("cube_h%d.off" % k)
    subprocess.run([sys.executable, str(MAKE_SURFACES), "cube", "--h", "1/%d" % k,
                    "-o", str(path)], check=True, stdout=subprocess.DEVNULL)
    with path.open() as f:
        f.readline()  # OFF
        return path, int(f.readline().split()[1])


def run_tetfront(tetfront, surface, directory):
    """One tetfront run. Returns dict(exit_code, stderr, wall_s, peak_rss_mb,
    report), report None when the run wrote none."""
    report_path = directory / "rep.json"
    if report_path.exists():
        report_path.unlink()
    command = [str(tetfront), "mesh", str(surface), "-o", str(directory / "out.mesh"),
               "--report", str(report_path), "--quiet"]
    with open(directory / "stdout.txt", "wb") as out, open(directory / "stderr.txt", "wb") as err:
        start = time.perf_counter()
        process = subprocess.Popen(command, stdout=out, stderr=err)
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.perf_counter() - start
    process.returncode = os.waitstatus_to_exitcode(status)
    report = json.loads(report_path.read_text()) if report_path.exists() else None
    return dict(exit_code=process.returncode, wall_s=wall,
                stderr=(directory / "stderr.txt").read_text(errors="replace"),
                peak_rss_mb=usage.ru_maxrss / 1024.0,  # Linux: KiB
                report=report)


def missing_report_key(report):
    """The first key of the report format that `report` lacks, or None."""
    needed = ["converged", "vertices", "tets", "stage1_tets", "stage2_tets", "seconds"]
    needed += ["seconds." + k for k in ("stage1", "stage2", "certify", "total")]
    needed += ["%s.%s" % (s, k) for s in REPORT_STATS for k in STAT_KEYS]
    for key in needed:
        node = report
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                return key
            node = node[part]
    return None


def failure_reason(run):
    """Why the run failed, or None if it exited 0 and converged."""
    reasons = []
    if run["exit_code"] != 0:
        reasons.append("tetfront exited with %d" % run["exit_code"])
    if run["report"] is None:
        reasons.append("it wrote no report")
    elif missing_report_key(run["report"]):
        reasons.append("its report has no key %r" % missing_report_key(run["report"]))
    elif not run["report"]["converged"]:
        reasons.append("the report says converged = false")
    return ", ".join(reasons) or None


def describe_failure(k, run):
    lines = ["h=1/%d: %s" % (k, failure_reason(run))]
    lines += ["  stderr: " + line for line in run["stderr"].rstrip().splitlines()]
    return "\n".join(lines)


def bench_one(k, tetfront, repeat):
    """Runs h = 1/k once, and up to `repeat` times when the run is short.
    Returns (row, failure message or None); the row is the median run."""
    with tempfile.TemporaryDirectory(prefix="tetfront_cube_") as tmp:
        directory = Path(tmp)
        surface, triangles = make_cube(k, directory)
        runs = []
        while True:
            run = run_tetfront(tetfront, surface, directory)
            runs.append(run)
            if failure_reason(run):
                return make_row(k, triangles, run, len(runs)), describe_failure(k, run)
            if len(runs) >= repeat or run["wall_s"] >= REPEAT_BELOW_SECONDS:
                break
    runs.sort(key=lambda r: r["report"]["seconds"]["total"])
    return make_row(k, triangles, runs[(len(runs) - 1) // 2], len(runs)), None


def make_row(k, triangles, run, runs):
    row = dict(h="1/%d" % k, k=k, triangles=triangles, runs=runs,
               exit_code=run["exit_code"], wall_s=run["wall_s"],
               peak_rss_mb=run["peak_rss_mb"])
    report = run["report"]
    if report is None or missing_report_key(report):
        row["converged"] = "FAIL: " + failure_reason(run)
        return row
    seconds = report["seconds"]
    tets = report["tets"]
    # The stages' share is of the generated tets: the optimisation's flips
    # and collapses then change the count.
    generated = report["stage1_tets"] + report["stage2_tets"]
    row.update(vertices=report["vertices"], tets=tets,
               stage1_tets=report["stage1_tets"], stage2_tets=report["stage2_tets"],
               stage1_pct=100.0 * report["stage1_tets"] / generated if generated else float("nan"),
               seconds=seconds["total"], stage1_s=seconds["stage1"],
               stage2_s=seconds["stage2"], optimize_s=seconds.get("optimize", 0.0),
               certify_s=seconds["certify"],
               tets_per_s=tets / seconds["total"] if seconds["total"] > 0 else float("nan"),
               dihedral_min=report["dihedral"]["min"],
               converged=("yes" if report["converged"] else "NO")
               + (" (exit %d)" % run["exit_code"] if run["exit_code"] else ""))
    for key in QUALITY_KEYS:
        row[key] = report[key]["mean"]
        row[key + "_frac"] = report[key]["frac_above_half"]
    return row


# ---------------------------------------------------------------------- fit

def fit_exponent(rows, with_log=True):
    """Least squares of log(t / log N) = log c + p log N (with_log; else of
    log t = log c + p log N, the plain power law) over the converged runs with
    t > FIT_MIN_SECONDS. Returns (p, c, used rows) or None."""
    used = [r for r in rows if r.get("converged") == "yes" and r["seconds"] > FIT_MIN_SECONDS
            and r["tets"] > 1]
    if len(used) < 2:
        return None
    xs = [math.log(r["tets"]) for r in used]
    ys = [math.log(r["seconds"] / (math.log(r["tets"]) if with_log else 1.0)) for r in used]
    if len(set(xs)) < 2:
        return None
    p, log_c = statistics.linear_regression(xs, ys)
    return p, math.exp(log_c), used


def fit_lines(rows):
    fit = fit_exponent(rows)
    if fit is None:
        return ["fit: not enough converged runs with t > %g s (need 2 distinct N)"
                % FIT_MIN_SECONDS]
    p, c, used = fit
    plain_p, plain_c, _ = fit_exponent(rows, with_log=False)
    return ["fit: t = c N^p log N with p = %.3f, c = %.3g s (paper: p = 1.18)" % (p, c),
            "plain power fit of the same runs: t = c N^p with p = %.3f, c = %.3g s"
            % (plain_p, plain_c),
            "fit used %d runs with t > %g s: h = %s"
            % (len(used), FIT_MIN_SECONDS, ", ".join(r["h"] for r in used))]


# ------------------------------------------------------------------- output

def cell(row, key):
    if key not in row:
        return "—"
    value = row[key]
    if key in QUALITY_KEYS:
        fraction = row[key + "_frac"]  # below 1, at most 99%: never a rounded-up 100%
        return "%.3f (%.0f%%)" % (value, min(100.0 * fraction, 99.0) if fraction < 1 else 100.0)
    formats = dict(stage1_pct="%.1f", seconds="%.3f", tets_per_s="%.0f",
                   peak_rss_mb="%.1f", dihedral_min="%.2f")
    return formats[key] % value if key in formats else str(value)


def markdown_table(rows):
    lines = ["| " + " | ".join(header for _, header in COLUMNS) + " |",
             "|" + "|".join("---:" for _ in COLUMNS) + "|"]
    lines += ["| " + " | ".join(cell(row, key) for key, _ in COLUMNS) + " |" for row in rows]
    return lines


def write_csv(path, rows):
    fields = [key for key, _ in COLUMNS] + ["%s_frac" % k for k in QUALITY_KEYS] + CSV_EXTRA
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields, restval="")
        writer.writeheader()
        for row in rows:
            writer.writerow({key: row[key] for key in fields if key in row})


def main(argv):
    args = parse_args(argv)
    if not os.access(args.tetfront, os.X_OK):
        print("cube_series: no executable tetfront at %s (use --tetfront)" % args.tetfront,
              file=sys.stderr)
        return 2
    rows, failures = [], []
    for k in args.ks:
        print("h=1/%d ..." % k, file=sys.stderr, flush=True)
        row, failure = bench_one(k, args.tetfront, args.repeat)
        rows.append(row)
        if failure:
            print(failure, file=sys.stderr, flush=True)
            failures.append(failure)
    lines = (["# tetfront unit-cube series (paper §3.1, Fig. 7)", ""]
             + machine_lines(args.tetfront) + ["", "seconds = report seconds.total"
             " (stage 1 + stage 2 + optimisation + certificate; tets are those written, %% Stage 1"
             " is of the generated tets); median of up to %d runs." % args.repeat, ""]
             + markdown_table(rows) + [""] + fit_lines(rows))
    if failures:
        lines += ["", "FAILED: %d run(s) did not converge or exited non-zero:" % len(failures)]
        lines += failures
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.out_md:
        args.out_md.write_text(text)
    if args.out_csv:
        write_csv(args.out_csv, rows)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
