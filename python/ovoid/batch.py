"""ovoid.batch: `ovoid check` over many files on a Dask distributed cluster.

    python3 -m ovoid.batch PATH... --scheduler local|ADDRESS [--workers N] --json-lines OUT
                           [--animation NAME|INDEX|all] [--frames A:B] [--fps F]
                           [--tolerance D] [--clearance D] [--proxies]

PATH: clips, scene files (.json) or folders (searched recursively for the extensions below,
sorted). One Dask task per file, each running ovoid.check_lines: OUT ('-' for stdout) gets the
lines `ovoid check PATH... --json-lines OUT` writes, byte for byte (up to stats.seconds, the run
time), one JSON report a line, in input order whatever finished first: a file
with several animations gives one line per animation, in file order; a file that cannot be
checked gives {"file": PATH, "error": MESSAGE} and the others still run. `--scheduler local`
starts a LocalCluster of N worker processes on this machine (one thread each); an ADDRESS
(tcp://host:8786) joins a running scheduler (`dask-scheduler` on one machine, `dask-worker
ADDRESS` on each of the others, every worker able to `import ovoid` and to read the paths).
Exit 0: no collision; 1: a collision in some file; 2: some file failed (or bad arguments).
"""
import argparse
import json
import os
import sys
import tempfile

# The extensions `ovoid check` searches a folder for (app/check_batch.cpp, check_extensions).
EXTENSIONS = (".bvh", ".gltf", ".glb", ".fbx", ".dae", ".x", ".ase", ".json")


def expand(paths):
    """Files in input order; a folder's files with a known extension, sorted, in its place."""
    out = []
    for path in paths:
        if os.path.isdir(path):
            found = []
            for root, _, names in os.walk(path):
                found += [os.path.join(root, n) for n in names
                          if os.path.splitext(n)[1].lower() in EXTENSIONS]
            out += sorted(found)
        else:
            out.append(path)
    return out


def report_lines(path, options):
    """The JSON lines of one file (runs on a worker): its reports, or its error line."""
    import ovoid  # on the worker

    try:
        lines = ovoid.check_lines(path, **options)
    except (ovoid.Error, RuntimeError, ValueError) as e:
        error = {"error": str(e), "file": path}  # keys in byte order, as the CLI writes them
        return [json.dumps(error, separators=(",", ":"), ensure_ascii=False)], False, True
    collided = any(json.loads(line).get("collisions") for line in lines)
    return lines, collided, False


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="python3 -m ovoid.batch",
        description="ovoid check over many files on a Dask cluster; one JSON report a line.")
    parser.add_argument("paths", nargs="+", metavar="PATH")
    parser.add_argument("--scheduler", required=True, metavar="local|ADDRESS")
    parser.add_argument("--workers", type=int, default=None, metavar="N",
                        help="worker processes of the local cluster (default: the CPU count)")
    parser.add_argument("--json-lines", required=True, metavar="OUT")
    parser.add_argument("--animation")
    parser.add_argument("--frames", metavar="A:B")
    parser.add_argument("--fps", type=float)
    parser.add_argument("--tolerance", type=float)
    parser.add_argument("--clearance", type=float)
    parser.add_argument("--proxies", action="store_true")
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error("--workers: must be >= 1 (got %d)" % args.workers)
    if args.workers is not None and args.scheduler != "local":
        parser.error("--workers: only with --scheduler local")
    return args


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    options = {k: getattr(args, k) for k in ("animation", "frames", "fps", "tolerance",
                                              "clearance")
               if getattr(args, k) is not None}
    if args.proxies:
        options["proxies"] = True
    files = expand(args.paths)

    from dask.distributed import Client, LocalCluster

    cluster = None
    scratch = None  # the local workers' spill folder, removed at the end
    if args.scheduler == "local":
        scratch = tempfile.TemporaryDirectory(prefix="ovoid-dask-")
        cluster = LocalCluster(n_workers=args.workers or os.cpu_count(), threads_per_worker=1,
                               processes=True, dashboard_address=None,
                               local_directory=scratch.name)
        client = Client(cluster)
    else:
        client = Client(args.scheduler)
    out = sys.stdout if args.json_lines == "-" else open(args.json_lines, "w")
    collided = failed = False
    try:
        # pure=False: a file checked twice in the list is two tasks, two lines.
        futures = client.map(report_lines, files, options=options, pure=False)
        for future in futures:  # input order; each line written as soon as its file is done
            lines, c, f = future.result()
            collided |= c
            failed |= f
            for line in lines:
                out.write(line + "\n")
            out.flush()
    finally:
        if out is not sys.stdout:
            out.close()
        client.close()
        if cluster is not None:
            cluster.close()
        if scratch is not None:
            scratch.cleanup()
    return 2 if failed else 1 if collided else 0


if __name__ == "__main__":
    sys.exit(main())
