#!/usr/bin/env python3
"""make compare-lammps: the same experiment in granseis and in LAMMPS, scene for scene.

The scaled scene of issue 13 (N = 800, L = 0.15444 m: the paper's bed depth; slider 25.74 mm,
8.752 g, k = 7.207 N/m, grooves 6 mm apart), for each disk slider kind and seed:
  bed       gs-pack (configs/paper/pack.toml, gamma_r = 1 kg/s, which LAMMPS can integrate)
            + gs-relax --slider-kind K  -> relaxed.h5
  lammps    gs-to-lammps + lmp + gs-from-lammps  (exact law, no contact history at start)
  exact     gs-shear --damping exact --drop-history  (like for like with lammps)
  twin      exact with dt x (1 + 1e-12): when it parts from exact and how far it strays is our
            own sensitivity to round-off (--modes lammps,exact,twin)
  lammps-twin  lammps with the deck's timestep x (1 + 1e-12): LAMMPS's own sensitivity, so
            that its seeds' spread is measured as ours is (--modes lammps,lammps-twin,...)
  stable    our recipe: a bed packed with the paper's table (gamma_r = 1e4), relaxed and sheared
            in its `stable` mode
each pulled slow (0.1 mm/s) and fast (1 m/s), from the relaxed state. Observables per run
(rows of the table): median v/c between slips (Udot < Udot_c), max and mean F/Mg, median,
10th and 90th percentile of the power, events above Udot_c (gs-events), events with S > S_c,
their median and largest S, largest v/c; fast: mean F,
CV of v/c, how deep the slider ploughs (initial minus lowest centre height). Written as a
Markdown table (mean ± standard deviation over seeds) to OUT.md and as JSON to OUT.json.

  compare_lammps.py --out docs/compare-lammps-tables [--seeds 1,2,3] [--slow 100] [--fast 3]
                    [--kinds lined-grooves,disk-row] [--work build/compare] [-j 2]
Standard library only; needs bin/gs-* and /usr/bin/lmp.
"""
import argparse
import concurrent.futures as cf
import json
import math
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.join(ROOT, "bin")
CFG = os.path.join(ROOT, "configs", "paper")
# The fill region of the full bed (0.3 x 1.5 m high) over the scaled length: 2.9137 L.
SCENE = ["--slider-length", "0.02574", "--slider-mass", "0.008752", "--spring-k", "7.207",
         "--groove-pitch", "0.006"]
UDOT_C, S_C, G = 1e-6, 1e-6, 10.0


def run(cmd, cwd=None, log=None):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if log:
        with open(log, "a") as f:
            f.write("$ " + " ".join(cmd) + "\n" + p.stderr)
    if p.returncode != 0:
        raise RuntimeError("%s failed (%d): %s" % (cmd[0], p.returncode, p.stderr.strip()[-500:]))
    return p.stdout


LOCK = []  # ["--lock-rotation"] with --lock-rotation


def bed(work, seed, kind, gamma_r):
    d = os.path.join(work, "%s-seed%d-gr%s" % (kind, seed, gamma_r))
    os.makedirs(d, exist_ok=True)
    relaxed = os.path.join(d, "relaxed.h5")
    if not os.path.exists(relaxed):
        log = os.path.join(d, "log.txt")
        run([os.path.join(BIN, "gs-pack"), "--config", os.path.join(CFG, "pack.toml"), "--grains", "800",
             "--length", "0.15444", "--fill-fraction", "2.9137", "--seed", str(seed), "--substrate-gamma-r", gamma_r, "-o",
             os.path.join(d, "bed.h5"), "-q"], log=log)
        run([os.path.join(BIN, "gs-relax"), "--config", os.path.join(CFG, "relax.toml"), "-i",
             os.path.join(d, "bed.h5"), "-o", relaxed, "--slider-kind", kind, "--threads", "1", "-q"] + SCENE + LOCK,
            log=log)
    return d, relaxed


def dataset(h5, name):
    """One numeric dataset of an HDF5 file, as a list (h5dump: the tools' files need no h5py)."""
    tab = h5 + "." + name.strip("/").replace("/", "_") + ".txt"
    run(["h5dump", "-d", name, "-y", "-w", "0", "-o", tab, h5])
    vals = [float(w) for w in open(tab).read().replace(",", " ").split()]
    os.remove(tab)
    return vals


def series_table(series):
    txt = series + ".txt"
    run([os.path.join(BIN, "gs-export"), "series", "-i", series, "-o", txt, "--columns", "t,force,y,vx,power",
         "--max-rows", "100000000", "--decimation", "stride", "-q"])
    rows = [list(map(float, l.split())) for l in open(txt) if l.strip() and not l.startswith("#")]
    os.remove(txt)
    return rows


def observables(series, speed, mass, fast, skip_s=0.0):
    """The table's rows of one series; a slow pull's first skip_s seconds (the transient of a
    start without contact history) are left out."""
    rows = series_table(series)
    t_from = rows[0][0]
    if not fast and skip_s > 0:
        kept = [r for r in rows if r[0] - rows[0][0] >= skip_s]
        if kept:
            rows, t_from = kept, kept[0][0]
    t, F, y, v, P = zip(*rows)
    quiet = [vi / speed for vi, p in zip(v, P) if p < UDOT_C]
    deciles = statistics.quantiles(P, n=10)  # the power's spread, not only its median
    o = {"creep_v_over_c": statistics.median(quiet) if quiet else float("nan"),
         "max_F_over_Mg": max(F) / (mass * G), "mean_F_over_Mg": statistics.fmean(F) / (mass * G),
         "median_power_W": statistics.median(P), "power_p10_W": deciles[0], "power_p90_W": deciles[-1],
         "largest_v_over_c": max(v) / speed}
    cat = series + ".catalog.h5"
    run([os.path.join(BIN, "gs-events"), "-i", series, "-o", cat, "--threshold", repr(UDOT_C), "-q"])
    # Events by onset, like every other row: none from the skipped start.
    sizes = [s for s, t in zip(dataset(cat, "/events/size"), dataset(cat, "/events/onset")) if t >= t_from]
    o["events"] = len(sizes)
    o["events_S_gt_Sc"] = sum(s > S_C for s in sizes)
    o["largest_S_J"] = max(sizes) if sizes else 0.0
    o["median_S_J"] = statistics.median(sizes) if sizes else float("nan")
    if fast:
        half = len(v) // 2
        vs = [vi / speed for vi in v[half:]]
        o["mean_F_N"] = statistics.fmean(F[half:])
        o["v_cv"] = statistics.pstdev(vs) / abs(statistics.fmean(vs))
        o["depth_m"] = y[0] - min(y)
    return o


# The twin: `exact` with dt changed by one part in 10^12. How soon it parts from `exact`, and
# how far its observables then stray, is our own sensitivity to round-off-sized differences;
# LAMMPS parting from `exact` no sooner, and by no more, is a difference of arithmetic, not
# of physics.
TWIN_DT_SCALE = "1.000000000001"


def scale_timestep(deck, factor):
    """The lammps-twin: LAMMPS's own deck with its timestep x factor (the step count stays), so
    LAMMPS's sensitivity to round-off is measured as ours is by the twin."""
    with open(deck) as f:
        lines = f.read().split("\n")
    hits = [i for i, ln in enumerate(lines) if ln.split()[:1] == ["timestep"]]
    if len(hits) != 1:
        raise RuntimeError("%s: expected one timestep line, found %d" % (deck, len(hits)))
    dt = float(lines[hits[0]].split()[1])
    lines[hits[0]] = "timestep        %r" % (dt * factor)
    with open(deck, "w") as f:
        f.write("\n".join(lines))


def parting_time(a, b, rel=1e-6):
    """First t at which the spring forces of two series differ by more than rel x max |F|."""
    ra, rb = series_table(a), series_table(b)
    scale = max(abs(r[1]) for r in ra) or 1.0
    for x, y in zip(ra, rb):
        if abs(x[1] - y[1]) > rel * scale:
            return x[0] - ra[0][0]
    return float("inf")


def series_path(d, mode, pull, dur):
    """A run is cached under its duration too, so that a longer pull is never answered by a
    shorter one made before."""
    return os.path.join(d, "%s-%s-%gs.series.h5" % (mode, pull, dur))


def one(work, seed, kind, mode, pull, dur, skip_s, report_only=False):
    speed = 1e-4 if pull == "slow" else 1.0
    d = os.path.join(work, "%s-seed%d-gr%s" % (kind, seed, "1e4" if mode == "stable" else "1"))
    out = series_path(d, mode, pull, dur)
    log = os.path.join(d, "log.txt")
    if report_only and not os.path.exists(out):
        raise RuntimeError("not run (--report-only)")
    if not os.path.exists(out):
        d, relaxed = bed(work, seed, kind, "1e4" if mode == "stable" else "1")
        if mode in ("lammps", "lammps-twin"):
            deck = os.path.join(d, "deck-" + pull + ("-twin" if mode == "lammps-twin" else ""))
            run([os.path.join(BIN, "gs-to-lammps"), "-i", relaxed, "-o", deck, "--speed", repr(speed),
                 "--duration", repr(dur), "--sample-every", "10", "-q"], log=log)
            if mode == "lammps-twin":
                scale_timestep(os.path.join(deck, "in.scene.lmp"), float(TWIN_DT_SCALE))
            run(["lmp", "-nocite", "-screen", "none", "-log", "log.lammps", "-in", "in.scene.lmp"], cwd=deck, log=log)
            run([os.path.join(BIN, "gs-from-lammps"), "-i", os.path.join(deck, "series.txt"), "-o", out, "-q"], log=log)
        else:
            extra = ["--damping", "exact", "--drop-history"] if mode in ("exact", "twin") else []
            if mode == "twin":
                extra += ["--dt-scale", TWIN_DT_SCALE]
            run([os.path.join(BIN, "gs-shear"), "-i", relaxed, "-o", out, "--state-out", out + ".state",
                 "--speed", repr(speed), "--duration", repr(dur), "--sample-every", "10", "--max-overlap", "0.9",
                 "--checkpoint-every", "600", "--resume-or-start", "--threads", "1", "-q"] + extra, log=log)
    return (kind, mode, pull, seed), observables(out, speed, 0.008752, pull == "fast", skip_s)


ROWS = [("creep_v_over_c", "median v/c between slips"), ("max_F_over_Mg", "max F / Mg"),
        ("mean_F_over_Mg", "mean F / Mg"), ("median_power_W", "median power [W]"),
        ("power_p10_W", "power, 10th percentile [W]"), ("power_p90_W", "power, 90th percentile [W]"),
        ("events", "events above Udot_c = 1e-6 W"), ("events_S_gt_Sc", "events with S > 1e-6 J"),
        ("median_S_J", "median S of those above Udot_c [J]"), ("largest_S_J", "largest S [J]"),
        ("largest_v_over_c", "largest v/c"), ("mean_F_N", "fast: mean F [N] (2nd half)"),
        ("v_cv", "fast: CV of v/c (2nd half)"), ("depth_m", "fast: slider depth [m]")]


def fmt(vals):
    vals = [v for v in vals if v is not None and not math.isnan(v)]
    if not vals:
        return "-"
    m = statistics.fmean(vals)
    s = statistics.stdev(vals) if len(vals) > 1 else 0.0
    return "%.3g ± %.2g" % (m, s) if len(vals) > 1 else "%.3g" % m


def write_report(out, lines, args, runs):
    """OUT.md (the table) and OUT.json (the arguments and every run's observables)."""
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    with open(out + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(out + ".json", "w") as f:
        json.dump({"args": args, "runs": runs}, f, indent=1)
    print("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "compare-lammps-tables"))
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "compare"))
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--kinds", default="lined-grooves,disk-row")
    ap.add_argument("--modes", default="lammps,exact,stable")
    ap.add_argument("--slow", type=float, default=100.0, help="slow pull [s]")
    ap.add_argument("--fast", type=float, default=3.0, help="fast pull [s]")
    ap.add_argument("--skip", type=float, default=10.0, help="slow pull: leave out its first seconds [s]")
    ap.add_argument("--report-only", action="store_true", help="tabulate the runs already made, run nothing")
    ap.add_argument("--lock-rotation", action="store_true", help="sliders that cannot turn (gs-relax --lock-rotation)")
    ap.add_argument("--pulls", default="fast,slow")
    ap.add_argument("-j", type=int, default=2)
    a = ap.parse_args()
    if a.lock_rotation:
        LOCK.append("--lock-rotation")
    pulls = a.pulls.split(",")
    seeds = [int(s) for s in a.seeds.split(",")]
    kinds, modes = a.kinds.split(","), a.modes.split(",")
    jobs = [(s, k, m, p, a.slow if p == "slow" else a.fast, a.skip) for k in kinds for s in seeds for p in pulls
            for m in modes]
    # Beds first (two jobs must not build the same bed), then the runs.
    for s in seeds if not a.report_only else []:
        for k in kinds:
            for gr in sorted({"1e4" if m == "stable" else "1" for m in modes}):
                bed(a.work, s, k, gr)
    res = {}
    with cf.ThreadPoolExecutor(max_workers=a.j) as ex:
        futures = {ex.submit(one, a.work, *j, a.report_only): j for j in jobs}
        for fu in cf.as_completed(futures):
            s_, k_, m_, p_ = futures[fu][:4]
            name = "%s/%s/%s/%d" % (k_, m_, p_, s_)
            try:
                res[name] = fu.result()[1]
                print("compare-lammps: %s done" % name, file=sys.stderr, flush=True)
            except Exception as e:  # one failed run is reported in the table, not fatal
                res[name] = {"error": str(e)}
                print("compare-lammps: %s FAILED: %s" % (name, e), file=sys.stderr, flush=True)
    L = ["# granseis vs LAMMPS, scene for scene (make compare-lammps)", "",
         "N = 800 scaled scene, seeds %s; %s; mean ± sd over seeds." % (a.seeds, "; ".join(
             ("slow %g s at 0.1 mm/s (first %g s left out)" % (a.slow, a.skip)) if p == "slow" else
             ("fast %g s at 1 m/s" % a.fast) for p in pulls)), "lammps: LAMMPS 29 Sep 2021 on gs-to-lammps's deck; exact: gs-shear --damping exact "
         "--drop-history (like for like); stable: our recipe (paper's table, gamma_r = 1e4, stable mode); twin: exact with dt x (1 + 1e-12), our own sensitivity to round-off; lammps-twin: the same for LAMMPS (its deck's timestep x (1 + 1e-12)).", ""]
    for k in kinds:
        for p in [q for q in ("slow", "fast") if q in pulls]:
            L.append("## %s, %s%s" % (k, p, ", rotation locked" if a.lock_rotation else ""))
            L.append("")
            L.append("| | " + " | ".join(modes) + " |")
            L.append("|---|" + "---|" * len(modes))
            for key, name in ROWS:
                if p == "slow" and key in ("mean_F_N", "v_cv", "depth_m"):
                    continue
                cells = [fmt([res.get("%s/%s/%s/%d" % (k, m, p, s), {}).get(key) for s in seeds]) for m in modes]
                if key == ROWS[0][0]:
                    n = [sum("error" not in res.get("%s/%s/%s/%d" % (k, m, p, s), {"error": 1}) for s in seeds) for m in modes]
                    L.append("| runs (seeds) | %s |" % " | ".join(str(x) for x in n))
                L.append("| %s | %s |" % (name, " | ".join(cells)))
            L.append("")
    others = [m for m in ("lammps", "twin", "lammps-twin") if m in modes]
    reference = {"lammps-twin": "lammps"}  # each twin parts from its own engine's run
    if "exact" in modes and others:
        L.append("## When the series part from `exact` (lammps-twin: from `lammps`; |dF| > 1e-6 max |F|), "
                 "seconds after the start")
        L.append("")
        L.append("| kind, pull, seed | " + " | ".join(others) + " |")
        L.append("|---|" + "---|" * len(others))
        for k in kinds:
            for p in pulls:
                for s_ in seeds:
                    d = os.path.join(a.work, "%s-seed%d-gr1" % (k, s_))
                    cells = []
                    for m in others:
                        ex = series_path(d, reference.get(m, "exact"), p, a.slow if p == "slow" else a.fast)
                        o = series_path(d, m, p, a.slow if p == "slow" else a.fast)
                        cells.append("%.4g" % parting_time(ex, o) if os.path.exists(ex) and os.path.exists(o) else "-")
                    L.append("| %s, %s, %d | %s |" % (k, p, s_, " | ".join(cells)))
        L.append("")
    write_report(a.out, L, vars(a), res)


if __name__ == "__main__":
    main()
