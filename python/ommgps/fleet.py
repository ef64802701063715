"""A fleet's trips on Dask: `python3 -m ommgps.fleet --trips TRIPS.csv`.

The trip list, options and outputs of `ommgps batch`, file for file: each trip is one Dask
task that runs it through libommgps's batch (the same code as `ommgps batch`), on an
existing cluster (--scheduler tcp://HOST:8786), on a LocalCluster of N worker processes
(--local N), or on all cores of this machine.

- Trips that share a route, a DTM and navigation files go to the same worker where it is
  free to take them (Dask may still move them, allow_other_workers), and each worker keeps
  the setups of its last few such groups loaded, as `ommgps batch` does.
- Outputs are written whole or not at all (a temporary renamed into place). A worker lost
  mid-trip: Dask reruns its trip elsewhere, and once every trip is done the temporaries a
  killed run left are removed, so no partial or duplicate output remains.
- The --summary CSV is `ommgps batch --summary`'s, one row per trip in list order, written
  once at the end through a temporary file.
- A trip that fails is reported with its id and line, the others go on; the exit status is
  then 1.
"""
import argparse
import importlib.util
import os
import sys
import threading

from . import _api, _native

PROGRAM = "ommgps.fleet"


def _arguments(argv):
    p = argparse.ArgumentParser(
        prog="python3 -m " + PROGRAM,
        description="Match every trip of a list as 'ommgps batch' does, as Dask tasks on a "
                    "cluster. A trip that fails is reported and the others go on; the exit "
                    "status is 1 if any failed.")
    p.add_argument("--trips", required=True, metavar="TRIPS.csv",
                   help="the trip list of 'ommgps batch' (paths relative to it)")
    p.add_argument("--scheduler", metavar="tcp://HOST:8786",
                   help="address of a running Dask scheduler (a cluster of many machines)")
    p.add_argument("--local", type=int, metavar="N",
                   help="start a LocalCluster of N worker processes (default: one per core)")
    p.add_argument("--route", metavar="ROUTE", help="route for the rows that name none")
    p.add_argument("--layer", metavar="NAME", help="layer of the route file")
    p.add_argument("--shape-id", metavar="ID", help="GTFS shape_id of the route")
    p.add_argument("--reverse", action="store_true", help="travel against the digitised direction")
    p.add_argument("--crs", metavar="CRS", help="projected CRS for the route ('utm': its UTM zone)")
    p.add_argument("--dtm", metavar="DTM", help="terrain raster for the rows that name none")
    p.add_argument("--geoid", metavar="MODEL", help="auto | none | a constant N in m | a grid")
    p.add_argument("--proj-path", action="append", default=[], metavar="DIR",
                   help="extra folder where PROJ looks for grids (repeatable)")
    p.add_argument("--nav", action="append", default=[], metavar="NAV",
                   help="RINEX navigation file for the rows that name none (repeatable)")
    p.add_argument("--pulses-per-metre", type=float, default=0.0, metavar="N",
                   help="pulses per metre of a count odometer, where a row gives none")
    p.add_argument("--config", metavar="FILE", help="JSON object of parameter: value pairs")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="set one parameter (after --config; see 'ommgps params')")
    p.add_argument("--summary", metavar="SUMMARY.csv", help="write the per-trip summary as CSV")
    p.add_argument("--no-postprocess", action="store_true",
                   help="skip the forward-backward post-processing")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    args = p.parse_args(argv)
    if args.scheduler and args.local:
        p.error("give --scheduler or --local, not both")
    if args.local is not None and args.local < 1:
        p.error("--local expects a number of workers >= 1")
    return args


def batch_settings(args):
    """What every worker needs to build its TripBatch: plain values, picklable and
    hashable, so that a worker keeps one batch (and its setups) per distinct settings."""
    route = (args.route, args.dtm, tuple(args.nav), args.layer, args.shape_id, args.reverse,
             args.crs, args.geoid, tuple(args.proj_path))
    return (route, args.pulses_per_metre, not args.no_postprocess, tuple(args.param),
            args.config or "")


def _defaults(route):
    return _api._route_request(*route)


_worker = threading.local()  # per worker thread: {settings: TripBatch}, {path: trip list}


def run_trip(trips_path, index, settings):
    """The task: trip `index` of the list, on this worker's batch for these settings.
    Returns (index, ok, error, summary row)."""
    if not hasattr(_worker, "batches"):
        _worker.batches, _worker.lists = {}, {}
    if trips_path not in _worker.lists:
        _worker.lists[trips_path] = _native.read_trip_list(trips_path)
    if settings not in _worker.batches:
        route, pulses, postprocess, params, config = settings
        _worker.batches[settings] = _native.TripBatch(_defaults(route), pulses, postprocess,
                                                      list(params), config)
    ok, error, row = _worker.batches[settings].run(_worker.lists[trips_path][index])
    return index, ok, error, row


def assign_workers(keys, workers):
    """Each group of trips sharing a setup key to one worker, largest groups first, each to
    the worker with the fewest trips so far: {key: worker address}."""
    sizes = {}
    for k in keys:
        sizes[k] = sizes.get(k, 0) + 1
    load = {w: 0 for w in workers}
    placed = {}
    for key in sorted(sizes, key=lambda k: (-sizes[k], k)):
        worker = min(workers, key=lambda w: (load[w], w))
        placed[key] = worker
        load[worker] += sizes[key]
    return placed


def _client(args):
    from distributed import Client, LocalCluster

    if args.scheduler:
        return Client(args.scheduler)
    workers = args.local or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True)
    return Client(cluster)


def _failure(trip, error):
    print("%s: trip '%s' (line %d of the list): %s" % (PROGRAM, trip.id, trip.line, error),
          file=sys.stderr)


def read_trips(args):
    """The trip list, each trip with a route (its own or --route), as `ommgps batch` checks
    before its first trip. InputError for a bad list."""
    trips = _native.read_trip_list(os.path.abspath(args.trips))
    defaults = _defaults(batch_settings(args)[0])
    for trip in trips:
        if not trip.route(defaults):
            raise SystemExit("%s: trip '%s' has no route: give --route" % (PROGRAM, trip.id))
    return trips


def run_fleet(args, trips, client):
    """Runs the list's trips on the client's cluster; returns the exit status."""
    from distributed import as_completed, progress

    trips_path = os.path.abspath(args.trips)
    settings = batch_settings(args)
    defaults = _defaults(settings[0])
    client.wait_for_workers(1)
    workers = sorted(client.scheduler_info()["workers"])
    placed = assign_workers([t.setup_key(defaults) for t in trips], workers)
    futures = [client.submit(run_trip, trips_path, i, settings, key="trip-%d-%s" % (i, t.id),
                             workers=[placed[t.setup_key(defaults)]], allow_other_workers=True,
                             pure=False)
               for i, t in enumerate(trips)]
    if not args.quiet and sys.stdout.isatty():
        progress(futures)
        print()
    index_of = {f.key: i for i, f in enumerate(futures)}
    rows = [None] * len(trips)
    failed = 0
    for future in as_completed(futures):
        index = index_of[future.key]
        try:
            _, ok, error, row = future.result()
        except Exception as e:  # the task itself failed (e.g. its workers kept dying)
            ok, error = False, "%s: %s" % (type(e).__name__, e)
            row = _native.failed_summary_row(trips[index], error)
        if not ok:
            failed += 1
            _failure(trips[index], error)
        rows[index] = row
    stray = sum(_native.remove_stray_outputs(t) for t in trips)  # what a killed run left
    if stray:
        print("%s: removed %d temporary file(s) left by lost workers" % (PROGRAM, stray),
              file=sys.stderr)
    if args.summary:
        _native.write_summary(args.summary, rows)
    if not args.quiet:
        print(_native.summary_header())
        for row in rows:
            print(row)
        print("%d of %d trips matched" % (len(trips) - failed, len(trips)))
    return 1 if failed else 0


def _dashboard_note():
    """Dask serves its dashboard only where Bokeh is installed (Debian 12 has no package)."""
    if importlib.util.find_spec("bokeh") is None:
        return " (served once Bokeh is installed: pip install bokeh)"
    return ""


def main(argv=None):
    args = _arguments(argv)
    try:
        trips = read_trips(args)
        with _client(args) as client:
            if not args.quiet:
                print("Dask dashboard: %s%s" % (client.dashboard_link, _dashboard_note()),
                      file=sys.stderr)
            return run_fleet(args, trips, client)
    except _native.InputError as e:
        print("%s: %s" % (PROGRAM, e), file=sys.stderr)
        return 1


if __name__ == "__main__":
    # Run as the module ommgps.fleet, not as __main__: Dask pickles a task's function by
    # reference to its module, which the workers import.
    from ommgps.fleet import main as module_main

    sys.exit(module_main())
