#!/usr/bin/env python3
"""zoomin.py: the 20-frame zoom-in benchmark (paper §5) on this machine, via mpirun.

Runs the sort-last renderer for every (scene, scheme, node count) asked for, reads the
renderer's own --report JSON files, and prints the paper's Tables 6/7 layout (Rend, Comp and
Total per scheme and node count, seconds per frame, maximum over nodes averaged over the
frames) with the rendering rate, then writes every number as CSV and the rate against node
count as a PNG plot (gnuplot), as the paper's Figs. 14-19.

Timings on a shared machine are noisy: compare them as ratios within one run.
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import time

SCHEMES = ["bs", "pp", "ppb", "dpf", "dpfl", "dpfs", "dpfsl"]
SCENES = ["teapot", "lattice", "tetra", "tree", "mountain"]


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--renderer", required=True, help="the delta_render program")
    ap.add_argument("--scenes", default="tetra", help="comma-separated (default tetra)")
    ap.add_argument("--schemes", default="pp,dpfsl", help="comma-separated (default pp,dpfsl)")
    ap.add_argument("--nodes", default="1,2,4", help="comma-separated node counts")
    ap.add_argument("--distribute", default="group-interleave")
    ap.add_argument("--res", type=int, default=512)
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--out", default="out/bench", help="folder for reports, CSV and plot")
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--hostfile", help="passed to mpirun, for a cluster")
    ap.add_argument("--report", help="only print the tables of these existing report files "
                    "(comma-separated); runs nothing")
    a = ap.parse_args()
    a.scenes = a.scenes.split(",")
    a.schemes = a.schemes.split(",")
    a.nodes = [int(n) for n in a.nodes.split(",")]
    for s in a.schemes:
        if s not in SCHEMES:
            ap.error("unknown scheme '%s' (one of %s)" % (s, ", ".join(SCHEMES)))
    for n in a.nodes:
        if n < 1:
            ap.error("node count %d out of range" % n)
    return a


def mpirun_command(a, n):
    cmd = [a.mpirun]
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    cmd += ["--oversubscribe", "--bind-to", "none"]
    if n > (os.cpu_count() or 1):
        # more ranks than cores: Open MPI's busy polling would starve the ranks that work; but
        # each empty poll then costs a sched_yield (~15 us), so only when oversubscribed
        cmd += ["--mca", "mpi_yield_when_idle", "1"]
    if a.hostfile:
        cmd += ["--hostfile", a.hostfile]
    return cmd + ["-np", str(n)]


def run_one(a, scene, scheme, n, path):
    cmd = mpirun_command(a, n) + [a.renderer, "--scene", scene, "--scheme", scheme,
                                  "--distribute", a.distribute, "--res", str(a.res),
                                  "--frames", str(a.frames), "--quiet", "--report", path]
    t0 = time.time()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        sys.stderr.write("zoomin: this run failed (exit %d):\n  %s\n%s" %
                         (p.returncode, " ".join(cmd), p.stdout))
        sys.exit(1)
    return time.time() - t0


def summarise(report):
    frames = report["frames"]
    k = len(frames)
    row = {
        "scene": report["scene"], "scheme": report["scheme"], "nodes": report["nodes"],
        "mesh": "%dx%d" % tuple(report["mesh"]), "distribute": report["distribute"],
        "triangles": report["triangles"], "frames": k,
        "rend_s": sum(f["rend_s"] for f in frames) / k,
        "comp_s": sum(f["comp_s"] for f in frames) / k,
        "total_s": sum(f["total_s"] for f in frames) / k,
        "gather_s": sum(f["gather_s"] for f in frames) / k,
        "bytes_per_frame": sum(sum(sum(nd["bytes_sent"]) for nd in f["nodes"]) for f in frames) / k,
    }
    row["rate_mtri_s"] = row["triangles"] / row["total_s"] / 1e6
    return row


def print_tables(rows):
    for scene in sorted(set(r["scene"] for r in rows)):
        sub = [r for r in rows if r["scene"] == scene]
        nodes = sorted(set(r["nodes"] for r in sub))
        schemes = [s for s in SCHEMES if any(r["scheme"] == s for r in sub)]
        print("\nThe time (in seconds per frame) for the \"%s\" scene, %d triangles, %d frames"
              % (scene, sub[0]["triangles"], sub[0]["frames"]))
        head = "%-8s %-6s" % ("scheme", "") + "".join("%12s" % ("N=%d" % n) for n in nodes)
        print(head)
        print("-" * len(head))
        for s in schemes:
            by_n = {r["nodes"]: r for r in sub if r["scheme"] == s}
            for key, label, fmt in (("rend_s", "Rend", "%12.4f"), ("comp_s", "Comp", "%12.4f"),
                                    ("total_s", "Total", "%12.4f"),
                                    ("rate_mtri_s", "Mtri/s", "%12.3f")):
                line = "%-8s %-6s" % (s.upper() if key == "rend_s" else "", label)
                for n in nodes:
                    line += fmt % by_n[n][key] if n in by_n else "%12s" % "-"
                print(line)
        if "pp" in schemes and "dpfsl" in schemes:
            print("DPFSL total / PP total: " + "  ".join(
                "N=%d %.2f" % (n, next(r["total_s"] for r in sub if r["scheme"] == "dpfsl" and r["nodes"] == n) /
                               next(r["total_s"] for r in sub if r["scheme"] == "pp" and r["nodes"] == n))
                for n in nodes if any(r["scheme"] == "pp" and r["nodes"] == n for r in sub)
                and any(r["scheme"] == "dpfsl" and r["nodes"] == n for r in sub)))


def write_csv(rows, path):
    keys = list(rows[0].keys())
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def plot(rows, out_dir):
    gnuplot = shutil.which("gnuplot")
    if not gnuplot:
        print("(gnuplot not found: no plot)")
        return None
    made = []
    for scene in sorted(set(r["scene"] for r in rows)):
        sub = [r for r in rows if r["scene"] == scene]
        schemes = [s for s in SCHEMES if any(r["scheme"] == s for r in sub)]
        plots = []
        for s in schemes:
            dat = os.path.join(out_dir, "rate-%s-%s.dat" % (scene, s))
            with open(dat, "w") as f:
                for r in sorted((r for r in sub if r["scheme"] == s), key=lambda r: r["nodes"]):
                    f.write("%d %.6f\n" % (r["nodes"], r["rate_mtri_s"]))
            plots.append("'%s' using 1:2 with linespoints title '%s'" % (dat, s.upper()))
        png = os.path.join(out_dir, "rate-%s.png" % scene)
        script = ("set terminal png size 640,480; set output '%s.tmp';"
                  "set title 'Rendering rate, %s (this machine)'; set xlabel 'nodes';"
                  "set ylabel 'million triangles/s'; set logscale x 2; set key left top;"
                  "set grid; plot %s\n") % (png, scene, ", ".join(plots))
        subprocess.run([gnuplot], input=script, text=True, check=True)
        os.replace(png + ".tmp", png)
        made.append(png)
    return made


def main():
    a = parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.report:
        rows = [summarise(json.load(open(p))) for p in a.report.split(",")]
    else:
        runs = [(sc, s, n) for sc in a.scenes for s in a.schemes for n in a.nodes]
        rows = []
        for i, (scene, scheme, n) in enumerate(runs):
            path = os.path.join(a.out, "report-%s-%s-%d.json" % (scene, scheme, n))
            print("[%d/%d] %s %s on %d node%s ..." % (i + 1, len(runs), scene, scheme, n,
                                                     "" if n == 1 else "s"), end="", flush=True)
            wall = run_one(a, scene, scheme, n, path)
            rows.append(summarise(json.load(open(path))))
            print(" %.1f s, %.3f M triangles/s" % (wall, rows[-1]["rate_mtri_s"]), flush=True)
    print_tables(rows)
    csv_path = os.path.join(a.out, "zoomin.csv")
    write_csv(rows, csv_path)
    print("\nevery number: %s" % csv_path)
    plots = plot(rows, a.out)
    if plots:
        print("plots: %s" % ", ".join(plots))


if __name__ == "__main__":
    main()
