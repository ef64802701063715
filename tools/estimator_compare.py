#!/usr/bin/python3
"""The paper's loop and the tight estimator side by side, in one run, scored over every
epoch of each truth, with rnx2rtkp's single point solution on the same RINEX:

  smartLoc Berlin   ../shared/data/smartloc-berlin-potsdamer-platz (tools/smartloc_convert.py:
                    route = the reference path, no offset, the stand-in DTM, the wheel
                    odometer; systems G,R, antenna 1.5 m); rnx2rtkp mask 15, broadcast
                    ionosphere, Saastamoinen, RAIM-FDE on, G+R, scored on the epochs it solves
  london-canyon     `ommgps simulate` on data/sample-route.geojson, seeds 1-8; and tight
                    again on each seed's trip with its route line written 2 m off (a lateral
                    error over 200 m, geometry.published_error_m), as the default
                    route_sigma_m says a real map may be

Both routes are exact. The simulator's route file says so (its accuracy_m field, 0 m; 2 m
on the line written off), and tight takes that for route_sigma_m; smartLoc's route, written
here, says nothing, and tight runs once more told so (route_sigma_m=0). Each seed runs once
more with the field unread (route_sigma_from_route=false), as a map that does not state its
error: there the line's 2 m stay in the bound. Beside them: how far the raw fixes could
narrow the line's 2 m at most (line_offset_seen), which is why such a bound stays wide.

Usage: tools/estimator_compare.py OMMGPS_EXE WORK_DIR [SHARED_DATA_DIR]
"""

import csv
import json
import math
import os
import subprocess
import sys

import numpy as np

from smartloc_compare import ecef_to_utm33

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def report_line(name, report):
    t, p = report.get("truth", {}), report.get("postprocessed", {}).get("truth", {})
    within = lambda r: r.get("uncertainty", {}).get("within_bound95")
    fmt = lambda v: "%.3f" % v if isinstance(v, float) else "-"
    total = report["epochs"]["total"]
    raw = report.get("raw_error_estimate", {}).get("median_abs_diff_m")
    return ("  %-22s causal %6.2f / %6.2f m  smoothed %6.2f / %6.2f m  positioned %5.1f %%  "
            "within bound95 %s / %s  raw-error diff %s m" %
            (name, t.get("mean", math.nan), t.get("p95", math.nan), p.get("mean", math.nan),
             p.get("p95", math.nan), 100.0 * p.get("n", t.get("n", 0)) / max(1, total),
             fmt(within(report)), fmt(within(report.get("postprocessed", {}))), fmt(raw)))


def mean_along_error(route_geojson, truth_csv, positions_csv):
    """Mean |along-track error| of a positions table against the truth, along the tangent of
    the given route at the truth's foot point (snapped within 50 m of the last one)."""
    line = np.array(json.load(open(route_geojson))["features"][0]["geometry"]["coordinates"])
    seg = line[1:] - line[:-1]
    length = np.linalg.norm(seg, axis=1)
    start = np.concatenate([[0.0], np.cumsum(length)])
    truth = {r["time"]: np.array([float(r["x"]), float(r["y"])])
             for r in csv.DictReader(open(truth_csv))}
    s_last, errors = 0.0, []
    for row in csv.DictReader(open(positions_csv)):
        t = truth.get(row["time"])
        if t is None or not row["x"]:
            continue
        near = np.flatnonzero((start[1:] >= s_last - 50.0) & (start[:-1] <= s_last + 50.0))
        u = np.clip(np.einsum("ij,ij->i", t - line[near], seg[near]) / length[near] ** 2, 0, 1)
        d = np.linalg.norm(line[near] + u[:, None] * seg[near] - t, axis=1)
        k = np.argmin(d)
        s_last = start[near[k]] + u[k] * length[near[k]]
        tangent = seg[near[k]] / length[near[k]]
        errors.append(abs((np.array([float(row["x"]), float(row["y"])]) - t) @ tangent))
    return sum(errors) / len(errors)


OFFSET_SEEN = ("  %-22s raw fixes cross-track %.1f m (median); "
               "the line's offset from them %.2f of 2 m at most")


def line_offset_seen(run_dir, name="tight", sigma_m=2.0, length_m=200.0):
    """What the raw fixes could tell of the route line's lateral offset, at most: a
    Gauss-Markov filter of the offset (sigma_m over length_m, the defaults of route_sigma_m
    and route_error_length_m) fed with each raw fix's cross-track distance from the matched
    line, every fix counted as new, its noise sigma and its outliers (over 50 m) known from
    the truth. Returns the fixes' median cross-track error and the filter's mean posterior
    sigma; a posterior near sigma_m: the fixes cannot narrow the line's offset."""
    rows = lambda f: {r["time"]: np.array([float(r["x"]), float(r["y"])])
                      for r in csv.DictReader(open(os.path.join(run_dir, f))) if r["x"]}
    truth, raw = rows("truth.csv"), rows(name + "-raw_fixes.csv")
    line = rows(name + "-postprocessed.csv")
    times = [t for t in sorted(line) if t in truth and t in raw]
    on = np.array([line[t] for t in times])
    tangent = np.gradient(on, axis=0)
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1), 1e-9)[:, None]
    left = np.stack([-tangent[:, 1], tangent[:, 0]], axis=1)
    offset = np.einsum("ij,ij->i", np.array([truth[t] for t in times]) - on, left)
    noise = np.einsum("ij,ij->i", np.array([raw[t] for t in times]) - on, left) - offset
    inlier = np.abs(noise) < 50.0
    noise_var = np.mean(noise[inlier] ** 2)
    moved = np.concatenate([[0.0], np.linalg.norm(np.diff(on, axis=0), axis=1)])
    var, posterior = sigma_m ** 2, []
    for k in range(len(times)):
        phi = math.exp(-moved[k] / length_m)
        var = phi * phi * var + (1.0 - phi * phi) * sigma_m ** 2
        if inlier[k]:
            var = var * noise_var / (var + noise_var)
        posterior.append(math.sqrt(var))
    return np.median(np.abs(noise[inlier])), np.mean(posterior)


def match(exe, out, args):
    subprocess.run([exe, "match", *args, "--out", out + ".csv", "--report", out + ".json",
                    "--quiet"], check=True)
    return json.load(open(out + ".json"))


def rnx2rtkp_errors(work, obs, navs, truth_csv):
    conf = os.path.join(work, "spp.conf")
    with open(conf, "w") as f:
        f.write("pos1-posmode=single\npos1-frequency=l1\npos1-elmask=15\npos1-ionoopt=brdc\n"
                "pos1-tropopt=saas\npos1-navsys=5\npos1-raimfde=on\nout-solformat=xyz\n")
    pos = os.path.join(work, "rnx2rtkp.pos")
    subprocess.run(["rnx2rtkp", "-k", conf, "-o", pos, obs, *navs], check=True,
                   stderr=subprocess.DEVNULL)
    to_utm = ecef_to_utm33()
    truth = {}
    for line in open(truth_csv).readlines()[1:]:
        t, x, y = line.split(",")[:3]
        truth[t[11:22]] = (float(x), float(y))
    errors = []
    for line in open(pos):
        if line.startswith("%"):
            continue
        p = line.split()
        key = p[1][:10]
        near = [k for k in truth if k.startswith(key)]
        if not near:
            continue
        x, y = to_utm.TransformPoint(float(p[2]), float(p[3]), float(p[4]))[:2]
        tx, ty = truth[near[0]]
        errors.append(math.hypot(x - tx, y - ty))
    return errors, len(truth)


def smartloc(exe, work, shared):
    data = os.path.join(shared, "smartloc-berlin-potsdamer-platz")
    if not os.path.isdir(data):
        print("smartLoc: %s absent, skipped" % data)
        return
    subprocess.run([sys.executable, os.path.join(HERE, "smartloc_convert.py"), data, work],
                   check=True, stdout=subprocess.DEVNULL)
    obs = os.path.join(data, "Berlin_Potsdamer_Platz.obs")
    navs = [os.path.join(data, n) for n in ("brdc1580.16n", "brdc1580.16g")]
    j = lambda n: os.path.join(work, n)
    common = ["--route", j("route.geojson"), "--dtm", j("dtm.tif"), "--geoid", "none", "--obs",
              obs, "--nav", navs[0], "--nav", navs[1], "--truth", j("truth.csv"), "--param",
              "offset_m=0", "--param", "antenna_height_m=1.5", "--param", "systems=G,R"]
    odo = ["--odometer", j("odometer.csv")]
    print("smartLoc Berlin Potsdamer Platz (every truth epoch):")
    errors, epochs = rnx2rtkp_errors(work, obs, navs, j("truth.csv"))
    errors.sort()
    print("  %-22s solves %d of %d epochs (%.1f %%): mean %.2f m, p95 %.2f m on those" %
          ("rnx2rtkp, RAIM", len(errors), epochs, 100.0 * len(errors) / epochs,
           sum(errors) / len(errors), errors[int(0.95 * (len(errors) - 1))]))
    # The route is the reference path itself: told so (route_sigma_m=0), the bound is the
    # filter's own.
    for name, args in (("paper", odo + ["--param", "estimator=paper"]),
                       ("tight", odo + ["--param", "estimator=tight"]),
                       ("tight, exact route", odo + ["--param", "route_sigma_m=0"]),
                       ("tight, no odometer", ["--param", "estimator=tight"])):
        print(report_line(name, match(exe, j(name.replace(", ", "-").replace(" ", "-")), common + args)))
        if name == "tight":
            print(OFFSET_SEEN % ("", *line_offset_seen(work)))
    # The same with the route moved 2 m left and simplified by 2 m (issue 14's map error);
    # the along-track error against the original route's tangent, beside the unmoved.
    moved = [a if a != j("route.geojson") else j("route-moved.geojson") for a in common]
    print(report_line("tight, moved route", match(exe, j("tight-moved"), moved + odo)))
    # Where the moved route's along error comes from: told the 2 m (offset_m=-2 takes the
    # line back), only the simplification's remains.
    told = [a if a != "offset_m=0" else "offset_m=-2" for a in moved]
    match(exe, j("tight-moved-told"), told + odo)
    along = lambda f: mean_along_error(j("route.geojson"), j("truth.csv"), j(f))
    pair = lambda name: (along(name + ".csv"), along(name + "-postprocessed.csv"))
    print("  %-22s mean |along| causal / smoothed: %.2f / %.2f m on the route, %.2f / %.2f m on "
          "the moved route, %.2f / %.2f m told its 2 m" %
          ("", *pair("tight"), *pair("tight-moved"), *pair("tight-moved-told")))


def canyon(exe, work):
    data = os.path.join(ROOT, "data")
    print("Simulated london-canyon on data/sample-route.geojson (every truth epoch):")
    def simulated(seed, d, extra=()):
        subprocess.run([exe, "simulate", "--route", os.path.join(data, "sample-route.geojson"),
                        "--dtm", os.path.join(data, "sample-dtm.tif"), "--preset",
                        "london-canyon", "--seed", str(seed), "--out", d, *extra], check=True,
                       stdout=subprocess.DEVNULL)
        j = lambda n: os.path.join(d, n)
        return j, ["--route", j("route.gpkg"), "--dtm", j("dtm.tif"), "--obs",
                   j("observations.rnx"), "--nav", j("navigation.rnx"), "--odometer",
                   j("odometer.csv"), "--pulses-per-metre", "4", "--truth", j("truth.csv")]

    for seed in range(1, 9):
        j, common = simulated(seed, os.path.join(work, "seed%d" % seed))
        for est in ("paper", "tight"):
            r = match(exe, j(est), common + ["--param", "estimator=" + est])
            print(report_line("seed %d %s" % (seed, est), r))
        print(OFFSET_SEEN % ("", *line_offset_seen(j(""))))
        # The simulator's route states its own error (accuracy_m, 0 m here); without it the
        # line's error is route_sigma_m's 2 m, which these pseudoranges cannot narrow.
        r = match(exe, j("tight-unstated"), common + ["--param", "route_sigma_from_route=false"])
        print(report_line("seed %d tight, line's 0 m unread" % seed, r))
        j, common = simulated(seed, os.path.join(work, "seed%d-route-off" % seed),
                              ["--param", "geometry.published_error_m=2"])
        print(report_line("seed %d tight, route 2 m off" % seed, match(exe, j("tight"), common)))


def main(exe, work, shared=os.path.join(ROOT, "..", "shared", "data")):
    os.makedirs(work, exist_ok=True)
    smartloc(exe, os.path.join(work, "smartloc"), shared)
    canyon(exe, os.path.join(work, "canyon"))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
