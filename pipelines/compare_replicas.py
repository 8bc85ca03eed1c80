#!/usr/bin/env python3
"""The base case's replicas side by side after their loading transients (issue 15, "Cheaper
loading": do the statistics after loading depend on the protocol?).

  pipelines/compare_replicas.py [--results results] [--out FILE]

For every results/base/rN (its protocol, and the series results-collect.sh joined for it,
listed in rN/analysed-segments) the segments are joined (gs-events --segments) at ONE
threshold for all, results/base/catalog.h5's Udot_c, so that an event means the same in
every column. Per replica: span, events and
their rate, time above Udot_c, the power's percentiles, the force's mean and spread, the
sizes' median and largest; between each replica and the first, two-sample Kolmogorov-Smirnov
tests of the sizes, durations and inter-event times (asymptotic p). Writes a markdown table
(default results/base/replicas.md). Standard library only; the tools do the reading.
"""

import argparse
import glob
import math
import os
import subprocess
import sys
import tempfile

BIN = "bin"


def run(*cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"compare_replicas: {' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def attrs(path):
    """gs-info's '/group @name = value [unit]' lines as {name: value}."""
    out = {}
    for line in run(f"{BIN}/gs-info", path).splitlines():
        f = line.split()
        if len(f) >= 4 and f[1].startswith("@") and f[2] == "=":
            out[f[1][1:]] = f[3]
    return out


def table(path):
    rows = []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(x) for x in line.split()])
    return rows


def ks_two_sample(a, b):
    """D and its asymptotic p (Kolmogorov's series with Stephens' small-sample correction)."""
    a, b = sorted(a), sorted(b)
    if not a or not b:
        return math.nan, math.nan
    i = j = 0
    d = 0.0
    while i < len(a) and j < len(b):
        x = min(a[i], b[j])
        while i < len(a) and a[i] <= x:
            i += 1
        while j < len(b) and b[j] <= x:
            j += 1
        d = max(d, abs(i / len(a) - j / len(b)))
    ne = len(a) * len(b) / (len(a) + len(b))
    lam = (math.sqrt(ne) + 0.12 + 0.11 / math.sqrt(ne)) * d
    p = 2 * sum((-1) ** (k - 1) * math.exp(-2 * k * k * lam * lam) for k in range(1, 101))
    return d, min(max(p, 0.0), 1.0)


def median(v):
    s = sorted(v)
    if not s:
        return math.nan
    n = len(s)
    return s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2])


def replica(results, r, threshold, tmp):
    keep = os.path.join(results, "base", f"r{r}")
    protocol = open(os.path.join(keep, "protocol")).read().strip()
    # The segments results-collect.sh joined into the pooled catalog (it writes the list).
    listed = os.path.join(keep, "analysed-segments")
    if not os.path.exists(listed):
        raise SystemExit(f"compare_replicas: {listed} is missing (scripts/results-collect.sh writes it)")
    segs = [line.strip() for line in open(listed) if line.strip()]
    for series in segs:
        if not os.path.exists(series):
            raise SystemExit(f"compare_replicas: {series} is gone (only its catalog is kept)")
    numbers = [int(os.path.basename(s)[4:7]) for s in segs]
    if not segs:
        return None
    cat = os.path.join(tmp, f"r{r}.catalog.h5")
    run(f"{BIN}/gs-events", "-i", *segs, "--segments", str(len(segs)), "--threshold", threshold, "-o", cat, "-q")
    a = attrs(cat)
    ev = os.path.join(tmp, f"r{r}.events.txt")
    run(f"{BIN}/gs-export", "catalog", "-i", cat, "-o", ev, "--s-c", "0", "-q")
    rows = table(ev)  # onset duration size peak replica tau tau_w ...
    force = []
    for s in segs:
        txt = os.path.join(tmp, "force.txt")
        run(f"{BIN}/gs-export", "series", "-i", s, "-o", txt, "--columns", "t,force", "--max-rows", "100000",
            "--decimation", "stride", "-q")
        force += [row[1] for row in table(txt)]
    mean_f = sum(force) / len(force)
    sd_f = math.sqrt(sum((f - mean_f) ** 2 for f in force) / len(force))
    span = float(a["span"])
    return dict(r=r, protocol=protocol, segments=f"{numbers[0]}-{numbers[-1]}", span=span,
                events=int(a["count"]), rate=int(a["count"]) / span * 100, active=100 * float(a["active_fraction"]),
                p10=float(a["power_p10"]), p50=float(a["power_median"]), p90=float(a["power_p90"]),
                force=mean_f, force_sd=sd_f, sizes=[row[2] for row in rows], durations=[row[1] for row in rows],
                taus=[row[5] for row in rows if not math.isnan(row[5])])


def main():
    global BIN
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", default="results")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--out", help="markdown table (default RESULTS/base/replicas.md)")
    a = ap.parse_args()
    BIN = a.bin
    pooled = os.path.join(a.results, "base", "catalog.h5")
    if not os.path.exists(pooled):
        raise SystemExit(f"compare_replicas: {pooled} is missing (scripts/results-collect.sh makes it)")
    threshold = attrs(pooled)["threshold"]
    reps = sorted(int(os.path.basename(d)[1:]) for d in glob.glob(os.path.join(a.results, "base", "r*"))
                  if os.path.isdir(d))
    with tempfile.TemporaryDirectory() as tmp:
        cols = [c for c in (replica(a.results, r, threshold, tmp) for r in reps) if c]
    if not cols:
        raise SystemExit("compare_replicas: no replica has an analysed segment")
    g = lambda v: f"{v:.3g}"
    rows = [("loading protocol", [c["protocol"] for c in cols]),
            ("segments analysed", [c["segments"] for c in cols]),
            ("span [s]", [f"{c['span']:.0f}" for c in cols]),
            ("events above Udot_c", [str(c["events"]) for c in cols]),
            ("events per 100 s", [f"{c['rate']:.1f}" for c in cols]),
            ("time above Udot_c [%]", [f"{c['active']:.1f}" for c in cols]),
            ("Udot 10 / 50 / 90 % [W]", [f"{g(c['p10'])} / {g(c['p50'])} / {g(c['p90'])}" for c in cols]),
            ("force mean ± sd [N]", [f"{c['force']:.3f} ± {c['force_sd']:.3f}" for c in cols]),
            ("median / largest S [J]", [f"{g(median(c['sizes']))} / {g(max(c['sizes'], default=math.nan))}"
                                        for c in cols]),
            ("median T [s]", [g(median(c["durations"])) for c in cols]),
            ("median tau [s]", [g(median(c["taus"])) for c in cols])]
    for key, name in (("sizes", "S"), ("durations", "T"), ("taus", "tau")):
        cells = ["(reference)"]
        for c in cols[1:]:
            d, p = ks_two_sample(cols[0][key], c[key])
            cells.append(f"D = {d:.2f}, p = {p:.2g}")
        rows.append((f"KS vs replica {cols[0]['r']}: {name}", cells))
    out = a.out or os.path.join(a.results, "base", "replicas.md")
    lines = [f"Replicas after loading, at one Udot_c = {float(threshold):.3g} W (results/base/catalog.h5's); "
             f"`pipelines/compare_replicas.py`.", "",
             "| | " + " | ".join(f"replica {c['r']}" for c in cols) + " |",
             "|---|" + "---|" * len(cols)]
    lines += [f"| {name} | " + " | ".join(cells) + " |" for name, cells in rows]
    with open(out + ".partial", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(out + ".partial", out)
    print("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
