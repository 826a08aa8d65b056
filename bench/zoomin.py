#!/usr/bin/env python3
"""zoomin.py: the 20-frame zoom-in benchmark of the paper (section 5) and its tables.

Runs the sort-last renderer for every (scene, scheme, node count, distribution) asked for, on
one of three machines, reads the renderer's own --report JSON files, and prints the paper's
tables in the paper's layout:
  Table 1   BS and PP composition time per image, with the prediction of equation (1)
  Table 3   per-scene statistics of the 20 frames (depth complexity, average triangle size)
  Table 4   DPF against DPFS and DPFL against DPFSL: time per frame and gain
  Table 5   the same as rendering rates, every scene
  Tables 6, 7  Rend, Comp and Total per scheme and node count (every scene, not only Teapot, Tree)
  Table 8   speedup and efficiency of DPFSL against the smallest node count run
  Table 9   PPB with interleaving (I) against group interleaving (GI)
  Table 10  gather time
and writes every number as CSV and JSON, and the rendering rate against node count as PNG plots
(gnuplot): one per scheme over the five scenes as the paper's Figs. 14-19, one per scene.

Machines:
  real    mpirun on this machine or a cluster (--hostfile): rates as measured. Shared machines
          are noisy: compare timings as ratios within one run.
  delta   the simulated Touchstone Delta (SimGrid SMPI, nx_shim/smpirun-delta, the mesh shapes
          of the paper: 2x4, 4x4, 4x8, 8x8, 8x16, 16x16, 16x32); deterministic, so runs may go
          in parallel (--jobs).
  modern  the same program on the simulated modern cluster (platforms/modern_512.xml).
A table is printed only where the runs give its cells; a missing cell prints as '-'.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import time

SCHEMES = ["bs", "pp", "ppb", "dpf", "dpfl", "dpfs", "dpfsl"]  # the paper's: "all", the paper preset
MODERN_SCHEMES = ["direct", "radixk", "swap23"]  # beside them, only when named (--schemes)
ALL_SCHEMES = SCHEMES + MODERN_SCHEMES
SCENES = ["teapot", "lattice", "tetra", "tree", "mountain"]
DISTRIBUTIONS = ["group-interleave", "interleave", "group"]
PAPER_NODES = [8, 16, 32, 64, 128, 256, 512]
FIGURES = {"pp": 14, "ppb": 15, "dpf": 16, "dpfl": 17, "dpfs": 18, "dpfsl": 19}
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_RENDERER = {
    "real": "build/delta_renderer/delta_sortlast",
    "delta": "build/smpi/delta_renderer/delta_sortlast_smpi",
    "modern": "build/smpi/delta_renderer/delta_sortlast_smpi",
}


def fail(msg):
    sys.stderr.write("zoomin: %s\n" % msg)
    sys.exit(2)


def comma_list(text, allowed, what, all_value):
    if text == "all":
        return list(all_value)
    items = [t for t in text.split(",") if t]
    for t in items:
        if allowed is not None and t not in allowed:
            fail("unknown %s '%s' (one of %s, or all)" % (what, t, ", ".join(allowed)))
    if not items:
        fail("empty %s list" % what)
    return items


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="\n".join(__doc__.split("\n")[2:]))
    ap.add_argument("--machine", choices=["real", "delta", "modern"], default="real")
    ap.add_argument("--preset", choices=["paper"],
                    help="paper: all five scenes, all seven schemes, 8 to 512 nodes, plus the "
                         "interleaved PPB runs of Table 9 (Lattice, Tetra)")
    ap.add_argument("--renderer", help="the sort-last program (default: %s for real, %s on the "
                    "simulated machines)" % (DEFAULT_RENDERER["real"], DEFAULT_RENDERER["delta"]))
    ap.add_argument("--stats-renderer", default="build/delta_renderer/delta_render",
                    help="one-node delta_render for Table 3's statistics (default %(default)s)")
    ap.add_argument("--scenes", help="comma-separated, or all (default tetra; all with --preset)")
    ap.add_argument("--schemes", help="comma-separated, or all: the paper's seven (default pp,dpfsl; all with "
                    "--preset); direct, radixk and swap23 only when named")
    ap.add_argument("--nodes", help="comma-separated node counts, or paper: 8,16,...,512 (default "
                    "1,2,4; paper with --preset)")
    ap.add_argument("--distribute", default="group-interleave",
                    help="comma-separated distributions (default group-interleave)")
    ap.add_argument("--subpixel", choices=["discard", "keep"], default="discard",
                    help="discard subpixel triangles as the paper did (default), or keep them")
    ap.add_argument("--res", type=int, default=512)
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--jobs", type=int, default=0,
                    help="runs at a time (default: 1 on the real machine, whose timings another "
                         "run would disturb; the core count on the simulated ones)")
    ap.add_argument("--out", default="out/bench", help="folder for reports, CSV, JSON and plots")
    ap.add_argument("--resume", action="store_true",
                    help="reuse a run's report when it is already in --out (same parameters)")
    ap.add_argument("--existing-only", action="store_true",
                    help="with --resume: tables of the reports already in --out, running none of "
                         "the missing runs (say which)")
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--hostfile", help="passed to mpirun, for a cluster (machine real)")
    ap.add_argument("--claims", default=os.path.join(ROOT, "bench", "paper_claims.json"),
                    help="the paper's constants, for equation (1) (default bench/paper_claims.json)")
    ap.add_argument("--report", help="only print the tables of these existing report files "
                    "(comma-separated); runs nothing")
    ap.add_argument("--renderer-args", default="",
                    help="more arguments for every run, e.g. '--buffer-bytes 8192'")
    a = ap.parse_args(argv)
    preset = {"scenes": "all", "schemes": "all", "nodes": "paper"} if a.preset == "paper" else \
        {"scenes": "tetra", "schemes": "pp,dpfsl", "nodes": "1,2,4"}
    for k, v in preset.items():
        if getattr(a, k) is None:
            setattr(a, k, v)
    a.scenes = comma_list(a.scenes, None, "scene", SCENES)
    a.schemes = comma_list(a.schemes, ALL_SCHEMES, "scheme", SCHEMES)
    a.distribute = comma_list(a.distribute, DISTRIBUTIONS, "distribution", DISTRIBUTIONS)
    if a.nodes == "paper":
        a.nodes = list(PAPER_NODES)
    else:
        try:
            a.nodes = [int(n) for n in a.nodes.split(",")]
        except ValueError:
            fail("--nodes '%s': expected comma-separated integers, or paper" % a.nodes)
    for n in a.nodes:
        if n < 1 or n > 4096:
            fail("node count %d out of range (1 to 4096)" % n)
    if a.machine == "modern" and max(a.nodes) > 512:
        fail("the modern cluster has 512 nodes")
    if a.frames < 1 or a.res < 64 or a.res > 2048:
        fail("--frames must be at least 1 and --res 64 to 2048")
    if a.existing_only and not a.resume:
        fail("--existing-only needs --resume")
    if a.jobs < 0:
        fail("--jobs must be positive")
    if a.jobs == 0:
        a.jobs = 1 if a.machine == "real" else (os.cpu_count() or 1)
    if not a.renderer:
        a.renderer = os.path.join(ROOT, DEFAULT_RENDERER[a.machine])
    return a


def planned_runs(a):
    runs = []
    for scene in a.scenes:
        for scheme in a.schemes:
            for n in a.nodes:
                if scheme == "bs" and n & (n - 1):
                    continue  # BS needs a power of two (the renderer refuses the rest)
                for d in a.distribute:
                    runs.append((scene, scheme, n, d))
    if a.preset == "paper":
        for scene in ("lattice", "tetra"):
            for n in a.nodes:
                run = (scene, "ppb", n, "interleave")
                if run not in runs:
                    runs.append(run)
    return runs


def launcher(a, n):
    if a.machine == "real":
        cmd = [a.mpirun]
        if os.geteuid() == 0:
            cmd.append("--allow-run-as-root")
        # more ranks than cores: the NX shim's waits yield the core (docs/NX.md, "Waiting")
        cmd += ["--oversubscribe", "--bind-to", "none"]
        if a.hostfile:
            cmd += ["--hostfile", a.hostfile]
        return cmd + ["-np", str(n)]
    cmd = [os.path.join(ROOT, "nx_shim", "smpirun-delta"), "-np", str(n)]
    if a.machine == "modern":
        cmd.append("--modern")
    return cmd


def report_name(a, run):
    scene, scheme, n, d = run
    return os.path.join(a.out, "report-%s-%s-%s-%d-%s.json" % (a.machine, scene, scheme, n, d))


def run_command(a, run, path):
    scene, scheme, n, d = run
    return launcher(a, n) + [a.renderer, "--scene", scene, "--scheme", scheme, "--distribute", d,
                             "--res", str(a.res), "--frames", str(a.frames), "--subpixel",
                             a.subpixel, "--quiet", "--report", path] + a.renderer_args.split()


def run_one(a, run):
    path = report_name(a, run)
    cmd = run_command(a, run, path)
    if a.resume and os.path.exists(path):
        try:
            rep = json.load(open(path))
            if rep.get("frames") and len(rep["frames"]) == a.frames and rep.get("width") == a.res:
                return run, path, 0.0, None
        except (OSError, ValueError):
            pass
    if a.existing_only:
        return run, path, 0.0, "SKIPPED"
    t0 = time.time()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.time() - t0
    if p.returncode != 0:
        return run, path, wall, "exit %d:\n  %s\n%s" % (p.returncode, " ".join(cmd), p.stdout[-4000:])
    return run, path, wall, None


def summarise(report, machine="report"):
    frames = report["frames"]
    k = len(frames)
    row = {
        "machine": machine, "scene": report["scene"], "scheme": report["scheme"],
        "nodes": report["nodes"], "mesh": "%dx%d" % tuple(report["mesh"]),
        "distribute": report["distribute"], "triangles": report["triangles"], "frames": k,
        "rend_s": sum(f["rend_s"] for f in frames) / k,
        "comp_s": sum(f["comp_s"] for f in frames) / k,
        "total_s": sum(f["total_s"] for f in frames) / k,
        "gather_s": sum(f["gather_s"] for f in frames) / k,
        "bytes_per_frame": sum(sum(sum(nd["bytes_sent"]) for nd in f["nodes"]) for f in frames) / k,
    }
    row["rate_mtri_s"] = row["triangles"] / row["total_s"] / 1e6 if row["total_s"] > 0 else 0.0
    return row


def find(rows, **key):
    for r in rows:
        if all(r[k] == v for k, v in key.items()):
            return r
    return None


def gain_pct(old, new):
    """Gain of new over old in percent as the paper's Table 4 computes it: (T_old - T_new) / T_old
    (its DPF 1.461 s against DPFS 1.489 s is -1.916%; T_old / T_new - 1 would give -1.88%)."""
    if not old or not new or new["total_s"] <= 0:
        return None
    return (old["total_s"] - new["total_s"]) / old["total_s"] * 100.0


def cell(v, fmt, width=10):
    return ("%*s" % (width, "-")) if v is None else (fmt % v).rjust(width)


def main_rows(rows):
    """The rows of the main distribution (group interleaving when present)."""
    ds = set(r["distribute"] for r in rows)
    main = "group-interleave" if "group-interleave" in ds else sorted(ds)[0]
    return [r for r in rows if r["distribute"] == main]


def ordered(values, order):
    return [v for v in order if v in values] + sorted(v for v in values if v not in order)


def mesh_of(rows, n):
    r = find(rows, nodes=n)
    return r["mesh"] if r else "-"


def equation1(n, mesh, z, m):
    """Equation (1): PP's composition cost on an r x c mesh, alpha + beta L + gamma per pixel."""
    r, c = (int(v) for v in mesh.split("x"))
    a, b, g = m["alpha_s"], m["beta_s_per_byte"], m["gamma_s_per_pixel"]
    pb = m.get("pixel_bytes", 8)
    return (r - 1) * (a + pb * z / r * b + z / r * g) + (c - 1) * (a + pb * z / n * b + z / n * g)


def table1(rows, res, claims, out):
    rows = main_rows(rows)
    nodes = sorted(set(r["nodes"] for r in rows if r["scheme"] in ("bs", "pp")))
    if not nodes:
        return None
    scenes = ordered(set(r["scene"] for r in rows if r["scheme"] in ("bs", "pp")), SCENES)
    m = claims.get("machine", {}) if claims else {}
    z = res * res
    out.append("\nTable 1. The image composition timings (seconds) at %d x %d for BS, PP, and the "
               "predicted values by (1)" % (res, res))
    out.append("(Comp per frame; the mean over the scenes run: %s)" % ", ".join(scenes))
    out.append("%6s %7s %10s %10s %10s" % ("nodes", "mesh", "BS", "PP", "eq. (1)"))
    data = []
    for n in nodes:
        vals = {}
        for s in ("bs", "pp"):
            got = [r["comp_s"] for r in rows if r["scheme"] == s and r["nodes"] == n]
            vals[s] = sum(got) / len(got) if got else None
        mesh = mesh_of([r for r in rows if r["scheme"] == "pp"] or rows, n)
        pred = equation1(n, mesh, z, m) if m and mesh != "-" else None
        out.append("%6d %7s %s %s %s" % (n, mesh, cell(vals["bs"], "%.4f"), cell(vals["pp"], "%.4f"),
                                         cell(pred, "%.4f")))
        data.append({"nodes": n, "mesh": mesh, "bs_comp_s": vals["bs"], "pp_comp_s": vals["pp"],
                     "eq1_s": pred})
    return data


def run_table3(a, scenes):
    """Table 3 from one-node renders: every frame's depth complexity and average triangle size."""
    prog = a.stats_renderer if os.path.isabs(a.stats_renderer) else os.path.join(ROOT, a.stats_renderer)
    if not os.path.exists(prog):
        print("(Table 3: %s not found; build it or give --stats-renderer)" % prog)
        return None
    stats = {}
    for scene in scenes:
        cmd = [prog, "--scene", scene, "--frames", str(a.frames), "--res", str(a.res), "--subpixel",
               a.subpixel]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if p.returncode != 0:
            fail("Table 3: %s failed (exit %d):\n%s" % (" ".join(cmd), p.returncode, p.stdout[-2000:]))
        stats[scene] = parse_frame_stats(p.stdout)
    return stats


FRAME_STAT = re.compile(r"^frame\s+(\d+)\s.*\bavg-size ([0-9.]+)\s+depth-complexity ([0-9.]+)")


def parse_frame_stats(text):
    frames = []
    for line in text.splitlines():
        m = FRAME_STAT.match(line)
        if m:
            frames.append({"frame": int(m.group(1)), "avg_triangle_size": float(m.group(2)),
                           "depth_complexity": float(m.group(3))})
    if not frames:
        fail("Table 3: no per-frame statistics in delta_render's output")
    return frames


def table3(stats, claims, out):
    if not stats:
        return None
    paper = (claims or {}).get("table3", {}).get("depth_complexity", {})
    out.append("\nTable 3. Some scene statistics of the test scenes in the %d zoom-in frames"
               % len(next(iter(stats.values()))))
    out.append("%-10s %-22s %-16s %-22s" % ("scene", "depth complexity", "paper", "avg triangle size"))
    data = {}
    for scene in ordered(set(stats), SCENES):
        fr = stats[scene]
        dc = [f["depth_complexity"] for f in fr]
        ts = [f["avg_triangle_size"] for f in fr]
        p = paper.get(scene)
        out.append("%-10s %-22s %-16s %-22s" % (
            scene, "%.2f to %.2f" % (min(dc), max(dc)), "%.2f to %.2f" % tuple(p) if p else "-",
            "%.2f to %.2f pixels" % (min(ts), max(ts))))
        data[scene] = {"depth_complexity": [min(dc), max(dc)], "avg_triangle_size": [min(ts), max(ts)],
                       "paper_depth_complexity": p, "frames": fr}
    return data


def table4(rows, out):
    rows = main_rows(rows)
    data = []
    for scene in ordered(set(r["scene"] for r in rows), SCENES):
        sub = [r for r in rows if r["scene"] == scene]
        pairs = [p for p in (("dpf", "dpfs"), ("dpfl", "dpfsl"))
                 if any(r["scheme"] == p[0] for r in sub) and any(r["scheme"] == p[1] for r in sub)]
        if not pairs:
            continue
        nodes = sorted(set(r["nodes"] for r in sub if r["scheme"] in sum(pairs, ())))
        out.append("\nTable 4. The total rendering time (seconds per frame) of DPF against DPFS and "
                   "DPFL against DPFSL, the \"%s\" scene (gain = (T_old - T_new) / T_old)" % scene)
        head = "%6s" % "nodes"
        for old, new in pairs:
            head += "%10s%10s%9s" % (old.upper(), new.upper(), "gain")
        out.append(head)
        for n in nodes:
            line = "%6d" % n
            rec = {"scene": scene, "nodes": n}
            for old, new in pairs:
                ro, rn = find(sub, scheme=old, nodes=n), find(sub, scheme=new, nodes=n)
                g = gain_pct(ro, rn)
                line += cell(ro and ro["total_s"], "%.4f") + cell(rn and rn["total_s"], "%.4f")
                line += cell(g, "%+.1f%%", 9)
                rec[old + "_total_s"] = ro and ro["total_s"]
                rec[new + "_total_s"] = rn and rn["total_s"]
                rec[new + "_gain_pct"] = g
            out.append(line)
            data.append(rec)
    return data


def table5(rows, out):
    rows = main_rows(rows)
    scenes = ordered(set(r["scene"] for r in rows if r["scheme"] in ("dpfl", "dpfsl")), SCENES)
    if not scenes:
        return None
    nodes = sorted(set(r["nodes"] for r in rows if r["scheme"] in ("dpfl", "dpfsl")))
    out.append("\nTable 5. The rendering rate (million triangles/s) of DPFL and DPFSL, and the gain")
    out.append("%-10s %6s %10s %10s %9s" % ("scene", "nodes", "DPFL", "DPFSL", "gain"))
    data = []
    for scene in scenes:
        for n in nodes:
            ro, rn = find(rows, scene=scene, scheme="dpfl", nodes=n), find(rows, scene=scene, scheme="dpfsl", nodes=n)
            if not ro and not rn:
                continue
            g = gain_pct(ro, rn)
            out.append("%-10s %6d %s %s %s" % (scene, n, cell(ro and ro["rate_mtri_s"], "%.3f"),
                                               cell(rn and rn["rate_mtri_s"], "%.3f"), cell(g, "%+.1f%%", 9)))
            data.append({"scene": scene, "nodes": n, "dpfl_rate": ro and ro["rate_mtri_s"],
                         "dpfsl_rate": rn and rn["rate_mtri_s"], "gain_pct": g})
    return data


def tables67(rows, out):
    rows = main_rows(rows)
    for scene in ordered(set(r["scene"] for r in rows), SCENES):
        sub = [r for r in rows if r["scene"] == scene]
        nodes = sorted(set(r["nodes"] for r in sub))
        schemes = [s for s in ALL_SCHEMES if any(r["scheme"] == s for r in sub)]
        number = {"teapot": "Table 6. ", "tree": "Table 7. "}.get(scene, "As Tables 6, 7: ")
        out.append("\n%sThe time (in seconds per frame) for the \"%s\" scene, %d triangles, %d frames"
                   % (number, scene, sub[0]["triangles"], sub[0]["frames"]))
        head = "%-8s %-6s" % ("scheme", "") + "".join("%12s" % ("N=%d" % n) for n in nodes)
        out.append(head)
        out.append("-" * len(head))
        for s in schemes:
            by_n = {r["nodes"]: r for r in sub if r["scheme"] == s}
            for key, label, fmt in (("rend_s", "Rend", "%12.4f"), ("comp_s", "Comp", "%12.4f"),
                                    ("total_s", "Total", "%12.4f"), ("rate_mtri_s", "Mtri/s", "%12.3f")):
                line = "%-8s %-6s" % (s.upper() if key == "rend_s" else "", label)
                for n in nodes:
                    line += fmt % by_n[n][key] if n in by_n else "%12s" % "-"
                out.append(line)
        if "pp" in schemes and "dpfsl" in schemes:
            ratios = []
            for n in nodes:
                pp, ds = find(sub, scheme="pp", nodes=n), find(sub, scheme="dpfsl", nodes=n)
                if pp and ds and pp["total_s"] > 0:
                    ratios.append("N=%d %.2f" % (n, ds["total_s"] / pp["total_s"]))
            if ratios:
                out.append("DPFSL total / PP total: " + "  ".join(ratios))


def table8(rows, out):
    rows = [r for r in main_rows(rows) if r["scheme"] == "dpfsl"]
    if not rows:
        return None
    nodes = sorted(set(r["nodes"] for r in rows))
    scenes = ordered(set(r["scene"] for r in rows), SCENES)
    out.append("\nTable 8. The speedup and efficiency of DPFSL against the smallest node count run "
               "(speedup = N0 T(N0) / T(N), efficiency = speedup / N)")
    out.append("%-10s" % "scene" + "".join("%14s" % ("N=%d" % n) for n in nodes))
    data = []
    for scene in scenes:
        sub = sorted((r for r in rows if r["scene"] == scene), key=lambda r: r["nodes"])
        base = sub[0]
        line = "%-10s" % scene
        for n in nodes:
            r = find(sub, nodes=n)
            if not r or r["total_s"] <= 0:
                line += "%14s" % "-"
                continue
            speedup = base["nodes"] * base["total_s"] / r["total_s"]
            eff = speedup / n
            line += "%14s" % ("%.1f / %.0f%%" % (speedup, eff * 100))
            data.append({"scene": scene, "nodes": n, "base_nodes": base["nodes"], "speedup": speedup,
                         "efficiency": eff})
        out.append(line)
    return data


def table9(rows, out):
    rows = [r for r in rows if r["scheme"] == "ppb"]
    scenes = [s for s in ordered(set(r["scene"] for r in rows), SCENES)
              if any(r["scene"] == s and r["distribute"] == "interleave" for r in rows)
              and any(r["scene"] == s and r["distribute"] == "group-interleave" for r in rows)]
    if not scenes:
        return None
    nodes = sorted(set(r["nodes"] for r in rows if r["scene"] in scenes))
    out.append("\nTable 9. The rendering rate (million triangles/s) with PPB using interleaving (I) "
               "and group interleaving (GI)")
    head = "%6s" % "nodes"
    for s in scenes:
        head += "%12s%12s" % (s + " I", s + " GI")
    out.append(head)
    data = []
    for n in nodes:
        line = "%6d" % n
        for s in scenes:
            ri = find(rows, scene=s, nodes=n, distribute="interleave")
            rg = find(rows, scene=s, nodes=n, distribute="group-interleave")
            line += cell(ri and ri["rate_mtri_s"], "%.3f", 12) + cell(rg and rg["rate_mtri_s"], "%.3f", 12)
            data.append({"scene": s, "nodes": n, "interleave_rate": ri and ri["rate_mtri_s"],
                         "group_interleave_rate": rg and rg["rate_mtri_s"]})
        out.append(line)
    return data


def median(v):
    v = sorted(v)
    k = len(v)
    return v[k // 2] if k % 2 else 0.5 * (v[k // 2 - 1] + v[k // 2])


def table10(rows, res, out):
    rows = main_rows(rows)
    nodes = sorted(set(r["nodes"] for r in rows if r["nodes"] > 1))
    if not nodes:
        return None
    out.append("\nTable 10. The image reconstruction (gather) timings (seconds) at %d x %d" % (res, res))
    out.append("%6s %7s %10s %10s %10s %6s" % ("nodes", "mesh", "median", "min", "max", "runs"))
    data = []
    for n in nodes:
        g = [r["gather_s"] for r in rows if r["nodes"] == n]
        out.append("%6d %7s %10.4f %10.4f %10.4f %6d" % (n, mesh_of(rows, n), median(g), min(g), max(g), len(g)))
        data.append({"nodes": n, "median_s": median(g), "min_s": min(g), "max_s": max(g), "runs": len(g)})
    return data


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write(text)
    os.replace(tmp, path)


def write_csv(rows, path):
    keys = list(rows[0].keys())
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def gnuplot_png(gnuplot, png, title, series):
    plots = ["'%s' using 1:2 with linespoints title '%s'" % (dat, name) for dat, name in series]
    script = ("set terminal png size 640,480; set output '%s.tmp'; set title '%s'; set xlabel 'nodes';"
              "set ylabel 'million triangles/s'; set logscale x 2; set key left top; set grid;"
              "plot %s\n") % (png, title, ", ".join(plots))
    p = subprocess.run([gnuplot], input=script, text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if p.returncode != 0:  # gnuplot's warnings (a one-point range) are not worth printing
        fail("gnuplot failed on %s:\n%s" % (png, p.stderr))
    os.replace(png + ".tmp", png)


def write_dat(path, rows):
    with open(path, "w") as f:
        for r in sorted(rows, key=lambda r: r["nodes"]):
            f.write("%d %.6f\n" % (r["nodes"], r["rate_mtri_s"]))


def plot(rows, out_dir, machine_label):
    gnuplot = shutil.which("gnuplot")
    if not gnuplot:
        print("(gnuplot not found: no plots)")
        return []
    rows = main_rows(rows)
    made = []
    scenes = ordered(set(r["scene"] for r in rows), SCENES)
    schemes = [s for s in ALL_SCHEMES if any(r["scheme"] == s for r in rows)]
    for scene in scenes:
        series = []
        for s in schemes:
            sub = [r for r in rows if r["scene"] == scene and r["scheme"] == s]
            if sub:
                dat = os.path.join(out_dir, "rate-%s-%s.dat" % (scene, s))
                write_dat(dat, sub)
                series.append((dat, s.upper()))
        png = os.path.join(out_dir, "rate-%s.png" % scene)
        gnuplot_png(gnuplot, png, "Rendering rate, %s (%s)" % (scene, machine_label), series)
        made.append(png)
    for s in schemes:
        if s not in FIGURES:
            continue
        series = [(os.path.join(out_dir, "rate-%s-%s.dat" % (sc, s)), sc) for sc in scenes
                  if any(r["scene"] == sc and r["scheme"] == s for r in rows)]
        png = os.path.join(out_dir, "fig%d-%s.png" % (FIGURES[s], s))
        gnuplot_png(gnuplot, png, "Fig. %d: the %s rendering rate (%s)" % (FIGURES[s], s.upper(), machine_label),
                    series)
        made.append(png)
    return made


def run_all(a, runs):
    rows, failures, skipped = [], [], []
    t_start = time.time()
    done = 0
    label = {"real": "this machine", "delta": "simulated Delta", "modern": "simulated modern cluster"}[a.machine]
    print("zoomin: %d run%s on %s, %d at a time; reports in %s" % (len(runs), "" if len(runs) == 1 else "s",
                                                                 label, a.jobs, a.out), flush=True)
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = [pool.submit(run_one, a, run) for run in runs]
        for fut in concurrent.futures.as_completed(futures):
            run, path, wall, err = fut.result()
            done += 1
            scene, scheme, n, d = run
            elapsed = time.time() - t_start
            eta = elapsed / done * (len(runs) - done)
            if err == "SKIPPED":
                skipped.append("%s %s %d %s" % (scene, scheme, n, d))
                continue
            if err:
                failures.append("%s %s %d %s: %s" % (scene, scheme, n, d, err))
                print("[%d/%d] %s %s on %d node%s, %s: FAILED" % (done, len(runs), scene, scheme, n,
                                                                  "" if n == 1 else "s", d), flush=True)
                continue
            row = summarise(json.load(open(path)), a.machine)
            rows.append(row)
            print("[%d/%d] %s %s on %d node%s (%s), %s: %s, %.3f M triangles/s; %d left, about %.0f s"
                  % (done, len(runs), scene, scheme, n, "" if n == 1 else "s", row["mesh"], d,
                     "reused" if wall == 0.0 else "%.1f s" % wall, row["rate_mtri_s"], len(runs) - done, eta),
                  flush=True)
    print("zoomin: %d runs in %.1f s of wall time" % (len(runs), time.time() - t_start), flush=True)
    if skipped:
        print("zoomin: %d runs have no report in %s and were not run (--existing-only): %s"
              % (len(skipped), a.out, ", ".join(skipped)), flush=True)
    if failures:
        sys.stderr.write("zoomin: %d run%s failed:\n%s\n" % (len(failures), "" if len(failures) == 1 else "s",
                                                           "\n".join(failures)))
    rows.sort(key=lambda r: (SCENES.index(r["scene"]) if r["scene"] in SCENES else 99, r["scene"],
                             ALL_SCHEMES.index(r["scheme"]) if r["scheme"] in ALL_SCHEMES else 99, r["nodes"], r["distribute"]))
    return rows, failures


def print_tables(rows, stats, res, claims):
    out = []
    tables = {"table1": table1(rows, res, claims, out)}
    tables["table3"] = table3(stats, claims, out)
    tables["table4"] = table4(rows, out)
    tables["table5"] = table5(rows, out)
    tables67(rows, out)
    tables["table8"] = table8(rows, out)
    tables["table9"] = table9(rows, out)
    tables["table10"] = table10(rows, res, out)
    print("\n".join(out))
    return out, tables


def main(argv=None):
    a = parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    claims = None
    if os.path.exists(a.claims):
        try:
            claims = json.load(open(a.claims))
        except ValueError as e:
            fail("%s: %s" % (a.claims, e))
    stats = None
    failures = []
    if a.report:
        rows = []
        res = a.res
        for p in a.report.split(","):
            try:
                rep = json.load(open(p))
                rows.append(summarise(rep))
                res = rep.get("width", res)
            except (OSError, ValueError, KeyError, TypeError) as e:
                fail("%s: not a sort-last report (%s)" % (p, e))
    else:
        if not os.path.exists(a.renderer):
            fail("%s not found: build first (cmake --build build), or give --renderer" % a.renderer)
        runs = planned_runs(a)
        if not runs:
            fail("nothing to run (BS needs a power-of-two node count)")
        rows, failures = run_all(a, runs)
        res = a.res
        stats = run_table3(a, ordered(set(r[0] for r in runs), SCENES))
        if not rows:
            sys.exit(1)
    text, tables = print_tables(rows, stats, res, claims)
    write_atomic(os.path.join(a.out, "tables.txt"), "\n".join(text) + "\n")
    csv_path = os.path.join(a.out, "zoomin.csv")
    write_csv(rows, csv_path)
    write_atomic(os.path.join(a.out, "zoomin.json"),
                 json.dumps({"machine": a.machine if not a.report else "report", "rows": rows,
                             "tables": tables}, indent=1, sort_keys=True) + "\n")
    print("\nevery number: %s, %s; the tables: %s" % (csv_path, os.path.join(a.out, "zoomin.json"),
                                                     os.path.join(a.out, "tables.txt")))
    label = {"real": "this machine", "delta": "simulated Delta", "modern": "simulated modern cluster"}.get(
        a.machine if not a.report else "", "reports")
    plots = plot(rows, a.out, label)
    if plots:
        print("plots: %s" % ", ".join(plots))
    if failures:
        sys.exit(1)


if __name__ == "__main__":
    main()
