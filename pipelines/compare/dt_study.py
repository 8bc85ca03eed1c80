#!/usr/bin/env python3
"""The time-step lever of issue 15: are the catalog's statistics converged in dt?

The paper sets dt = 0.05/omega_n; which contact's omega_n it means is open. Ours (configs/
paper, omega-basis = "stiffest") is the stiffest contact's; the median contact's is 1.6-1.75x
longer, i.e. that much cheaper per simulated second. On the scaled scene of compare-lammps
(N = 800 at the paper's bed depth, the lined-grooves slider, our stable recipe with the
paper's table), for each seed the same relaxed bed is pulled slow at

  dt x 0.5        (the reference: half our step)
  dt x 1          (ours, the stiffest basis)
  dt x omega_stiffest/omega_median   (the median basis)

and the rows of compare-lammps (creep, forces, events, sizes) are tabulated mean +- sd over
seeds, with the events' rate; then each run cut as results/ cuts the full bed (gs-events
--threshold-rule floor), its events after the skipped start pooled over seeds per dt: rate,
median S and T, and two-sample KS p against dt/2's.
Converged means: every row of a basis within the seed-to-seed spread of the dt/2 reference,
and its pooled S and T not distinguishable from dt/2's.

  dt_study.py --out build/dt-study/table [--seeds 1,2,3] [--slow 300] [--skip 30] [-j 2]
Standard library only; needs bin/gs-*.
"""
import argparse
import concurrent.futures as cf
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import compare_lammps as cl  # noqa: E402  (the scaled scene, its beds and observables)
import compare_replicas  # noqa: E402
from compare_replicas import attrs, ks_two_sample  # noqa: E402

compare_replicas.BIN = cl.BIN  # attrs() calls gs-info from wherever the script is run

KIND = "lined-grooves"


def omega_ratio(relaxed):
    a = attrs(relaxed)
    return float(a["omega_stiffest"]) / float(a["omega_median"])


def one(work, seed, scale_name, dur, skip):
    d, relaxed = cl.bed(work, seed, KIND, "1e4")
    scale = omega_ratio(relaxed) if scale_name == "median" else float(scale_name)
    out = os.path.join(d, "dt-%s-%gs.series.h5" % (scale_name, dur))
    if not os.path.exists(out):
        cl.run([os.path.join(cl.BIN, "gs-shear"), "-i", relaxed, "-o", out, "--state-out", out + ".state",
                "--speed", "1e-4", "--duration", repr(dur), "--sample-every", "10", "--dt-scale", repr(scale),
                "--checkpoint-every", "600", "--resume-or-start", "--threads", "1", "-q"],
               log=os.path.join(d, "log.txt"))
    cached = out + ".observables-skip%g.json" % skip  # the rows cost a full export of the series
    if os.path.exists(cached) and os.path.getmtime(cached) > os.path.getmtime(out):
        with open(cached) as f:
            o = json.load(f)
    else:
        o = cl.observables(out, 1e-4, 0.008752, False, skip)
        with open(cached, "w") as f:
            json.dump(o, f)
    o["dt_scale"] = scale
    o["events_per_s"] = o["events_S_gt_Sc"] / (dur - skip)
    # The catalog as results/ cuts it: Udot_c by the floor rule of this series (the fixed 1e-6
    # W lies on the scaled scene's creep floor, where an "event" is a fluctuation of the creep
    # and its duration measures the floor, not a slip); its events after the skipped start.
    cat = out + ".floor-catalog.h5"
    if not os.path.exists(cat):
        cl.run([os.path.join(cl.BIN, "gs-events"), "-i", out, "-o", cat, "--threshold-rule", "floor", "-q"])
    t0 = first_time(out)
    onset, size, duration = (cl.dataset(cat, "/events/" + n) for n in ("onset", "size", "duration"))
    keep = [k for k in range(len(size)) if onset[k] - t0 >= skip]
    o["floor_udot_c"] = float(attrs(cat)["threshold"])
    o["floor_events_per_s"] = len(keep) / (dur - skip)
    o["sizes"] = [size[k] for k in keep]
    o["durations"] = [duration[k] for k in keep]
    return o


def first_time(series):
    """The series' first t [s]: its events' onsets are on the same clock."""
    txt = cl.run(["h5dump", "-d", "/series/t", "-s", "0", "-c", "1", "-y", "-w", "0", series])
    return float(txt.split("DATA {")[1].split("}")[0].split()[-1].rstrip(","))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(cl.ROOT, "build", "dt-study", "table"))
    ap.add_argument("--work", default=os.path.join(cl.ROOT, "build", "dt-study"))
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--scales", default="0.5,1,median")
    ap.add_argument("--slow", type=float, default=300.0, help="pull duration [s]")
    ap.add_argument("--skip", type=float, default=30.0, help="leave out the first seconds [s]")
    ap.add_argument("-j", type=int, default=2)
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(",")]
    scales = a.scales.split(",")
    for s in seeds:  # beds first: two jobs must not build the same bed
        cl.bed(a.work, s, KIND, "1e4")
    res = {}
    with cf.ThreadPoolExecutor(max_workers=a.j) as ex:
        futures = {ex.submit(one, a.work, s, m, a.slow, a.skip): (s, m) for s in seeds for m in scales}
        for fu in cf.as_completed(futures):
            s, m = futures[fu]
            try:
                res["%s/%d" % (m, s)] = fu.result()
                print("dt-study: dt x %s, seed %d done" % (m, s), file=sys.stderr, flush=True)
            except Exception as e:
                res["%s/%d" % (m, s)] = {"error": str(e)}
                print("dt-study: dt x %s, seed %d FAILED: %s" % (m, s, e), file=sys.stderr, flush=True)
    rows = [("dt_scale", "dt / ours")] + [r for r in cl.ROWS if r[0] not in ("mean_F_N", "v_cv", "depth_m")] + \
        [("events_per_s", "events with S > 1e-6 J per second")]
    L = ["# dt convergence on the scaled scene (pipelines/compare/dt_study.py)", "",
         "N = 800, %s slider, stable recipe (paper's table), 0.1 mm/s for %g s (first %g s left out), "
         "seeds %s; mean ± sd over seeds." % (KIND, a.slow, a.skip, a.seeds), "",
         "| | " + " | ".join("dt x " + m for m in scales) + " |", "|---|" + "---|" * len(scales)]
    for key, name in rows:
        L.append("| %s | %s |" % (name, " | ".join(cl.fmt([res.get("%s/%d" % (m, s), {}).get(key) for s in seeds])
                                                    for m in scales)))
    # The floor-rule catalogs pooled over seeds, each dt against the first scale's (dt/2).
    for key, name in (("floor_udot_c", "floor rule: Udot_c [W]"), ("floor_events_per_s", "floor rule: events per second")):
        L.append("| %s | %s |" % (name, " | ".join(cl.fmt([res.get("%s/%d" % (m, s), {}).get(key) for s in seeds])
                                                    for m in scales)))
    pooled = {m: {k: [x for s in seeds for x in res.get("%s/%d" % (m, s), {}).get(k, [])]
                  for k in ("sizes", "durations")} for m in scales}
    ref = scales[0]
    L.append("| floor rule, pooled over seeds: events | %s |" % " | ".join(str(len(pooled[m]["sizes"])) for m in scales))
    for key, name in (("sizes", "S [J]"), ("durations", "T [s]")):
        L.append("| floor rule, pooled: median %s | %s |" % (name, " | ".join(
            "%.3g" % statistics.median(pooled[m][key]) if pooled[m][key] else "-" for m in scales)))
        L.append("| floor rule, pooled: KS p of %s against dt x %s | %s |" % (name.split()[0], ref, " | ".join(
            "%.2g" % ks_two_sample(pooled[m][key], pooled[ref][key])[1] if m != ref else "(reference)"
            for m in scales)))
    cl.write_report(a.out, L, vars(a), res)


if __name__ == "__main__":
    main()
