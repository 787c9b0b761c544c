"""Corpus throughput and memory of kosei-cli batch, in one process and on two Dask workers.

    PYTHONPATH=build/python /usr/bin/python3 bench/corpus_throughput.py \\
        --kosei-cli build/cli/kosei-cli --data ../shared/data [--workers 2] [--memory-seconds 90]

Not a test (README "Performance"). The corpus is every pair of the eleven Bandai wave takes (55)
plus every pair of the three walks (3): 58 analyse tasks, made by ``kosei-cli manifest pairs``.

1. Throughput: the corpus run by one ``kosei-cli batch`` process, then by ``kosei_dask`` on a
   LocalCluster of --workers single-threaded worker processes (one ``kosei-cli batch --task I``
   process per task), and by --workers ``kosei-cli batch --shard I/N`` processes side by side
   (for comparison: one process per core, no Dask), each into a fresh folder; tasks per second,
   per core, and the scaling.
2. Memory: peak resident memory from GNU time (``/usr/bin/time -f %M``, Debian package time:
   its own ~1 MiB is below anything measured; ``ru_maxrss`` read in Python would include the
   spawning interpreter's memory, which Linux carries across exec) of ``kosei-cli batch --task I``
   for every task (one pair's analysis: the largest is the figure to compare with) and of one
   ``kosei-cli batch`` process over a manifest of the corpus repeated with distinct ids, up to
   --memory-tasks (1,000) or as many as --memory-seconds allow at the measured Dask rate; then the
   same manifest on the Dask workers, with every worker process's own peak (VmHWM) before and after:
   a worker holds one kosei-cli process at a time, so only Dask's own bookkeeping grows with the
   number of tasks, not the analyses.

Prints a summary and, last, one JSON line with every figure. Temporary files only; the data is
read, never written.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

import kosei_dask

GNU_TIME = "/usr/bin/time"


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--kosei-cli", default=os.environ.get("KOSEI_CLI", "build/cli/kosei-cli"))
    p.add_argument("--data", default=os.environ.get("KOSEI_SHARED_DATA_DIR", "../shared/data"))
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--memory-tasks", type=int, default=1000,
                   help="tasks of the repeated manifest at most (default 1000)")
    p.add_argument("--memory-seconds", type=float, default=90.0,
                   help="fewer tasks when --memory-tasks would take longer than this on Dask")
    return p.parse_args(argv)


def corpus_manifest(cli, data, folder):
    """Writes folder/corpus.jsonl (55 wave pairs + 3 walk pairs); returns its path."""
    bandai = os.path.join(data, "bandai-styles")
    waves = os.path.join(bandai, "wave-both-hands")
    walks = sorted(os.path.join(bandai, n) for n in os.listdir(bandai)
                   if n.startswith("dataset-2_walk_") and n.endswith(".bvh"))
    lines = []
    for name, inputs in (("waves", [waves]), ("walks", walks)):
        part = os.path.join(folder, name + ".jsonl")
        subprocess.run([cli, "manifest", "pairs", *inputs, "-o", part], check=True,
                       capture_output=True)
        with open(part) as f:
            lines += [line for line in f.read().splitlines() if line.strip()]
    path = os.path.join(folder, "corpus.jsonl")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path, lines


def repeated_manifest(lines, count, folder):
    """`count` tasks: the corpus lines repeated, each copy's ids suffixed -rN."""
    out = []
    for n in range(count):
        task = json.loads(lines[n % len(lines)])
        task["id"] += "-r%d" % (n // len(lines))
        out.append(json.dumps(task))
    path = os.path.join(folder, "repeated.jsonl")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
    return path


def run_batch(cli, manifest, outdir, *task):
    """One kosei-cli batch process (optionally --task I) under GNU time:
    (wall s, peak RSS KiB, the batch's totals, CPU s: user + system)."""
    cmd = [GNU_TIME, "-f", "%M %U %S", cli, "batch", manifest, "-o", outdir, *task]
    start = time.monotonic()
    done = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - start
    if done.returncode != 0:
        raise RuntimeError("kosei-cli batch failed (%d): %s" % (done.returncode,
                                                                 done.stderr[-2000:]))
    peak, user, system = done.stderr.strip().splitlines()[-1].split()
    return wall, int(peak), json.loads(done.stdout.strip().splitlines()[-1]), \
        float(user) + float(system)


def run_shards(cli, manifest, outdir, shards):
    """`shards` kosei-cli batch --shard I/N processes at once: their wall s."""
    start = time.monotonic()
    procs = [subprocess.Popen([cli, "batch", manifest, "-o", outdir, "--shard",
                               "%d/%d" % (i, shards)], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL) for i in range(shards)]
    codes = [p.wait() for p in procs]
    if any(codes):
        raise RuntimeError("kosei-cli batch --shard failed: exit codes %s" % codes)
    return time.monotonic() - start


def own_peak_rss_kb():
    """The calling process's own peak resident memory (VmHWM) in KiB, run on each worker."""
    with open("/proc/self/status") as f:
        return int(f.read().split("VmHWM:")[1].split()[0])


def own_cpu_s():
    """(this process's CPU s, its reaped children's CPU s), user + system, run on each worker."""
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime, kids.ru_utime + kids.ru_stime


def run_dask(client, cli, manifest, outdir, shards=None):
    """The manifest on the client's workers (one Dask task per manifest task, or `shards` Dask
    tasks of one kosei-cli process each): (wall s, results, the workers' CPU s, their kosei-cli
    processes' CPU s); every task must be done."""
    before = client.run(own_cpu_s)
    start = time.monotonic()
    results = kosei_dask.run_manifest(manifest, outdir, client, cli, shards=shards)
    wall = time.monotonic() - start
    after = client.run(own_cpu_s)
    failed = [r.id for r in results if r.run != "done"]
    if failed:
        raise RuntimeError("Dask run: tasks not done: %s" % failed)
    own = sum(after[w][0] - before[w][0] for w in after)
    kids = sum(after[w][1] - before[w][1] for w in after)
    return wall, results, own, kids


def main(argv):
    args = parse_args(argv)
    cli = kosei_dask.locate_cli(args.kosei_cli)
    if not os.access(GNU_TIME, os.X_OK):
        sys.exit("corpus_throughput: needs GNU time at %s (Debian package time)" % GNU_TIME)
    from dask.distributed import Client, LocalCluster
    r = {"date_utc": time.strftime("%Y-%m-%d %H:%M", time.gmtime()),
         "load_average_1min_before": os.getloadavg()[0], "cores": os.cpu_count()}
    with tempfile.TemporaryDirectory() as tmp, \
            LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                         dashboard_address=None) as cluster, Client(cluster) as client:
        client.wait_for_workers(args.workers)
        manifest, lines = corpus_manifest(cli, args.data, tmp)
        tasks = len(lines)
        wall1, rss1, totals, cpu1 = run_batch(cli, manifest, os.path.join(tmp, "single"))
        assert totals["done"] == tasks, totals
        workers_idle = sorted(client.run(own_peak_rss_kb).values())
        wall2, _, worker_cpu, kosei_cpu = run_dask(client, cli, manifest,
                                                   os.path.join(tmp, "dask"))
        single_rate, dask_rate = tasks / wall1, tasks / wall2
        r.update({"tasks": tasks, "single_wall_s": round(wall1, 3),
                  "single_tasks_per_s": round(single_rate, 2), "single_peak_rss_kb": rss1,
                  "single_cpu_ms_per_task": round(1000 * cpu1 / tasks, 1),
                  "dask_workers": args.workers, "dask_wall_s": round(wall2, 3),
                  "dask_tasks_per_s": round(dask_rate, 2),
                  "dask_tasks_per_s_per_core": round(dask_rate / args.workers, 2),
                  "scaling": round(dask_rate / single_rate, 2),
                  "dask_kosei_cpu_ms_per_task": round(1000 * kosei_cpu / tasks, 1),
                  "dask_worker_cpu_ms_per_task": round(1000 * worker_cpu / tasks, 1)})
        wall6, _, _, _ = run_dask(client, cli, manifest, os.path.join(tmp, "dask-shards"),
                                  shards=2 * args.workers)
        r.update({"dask_shards": 2 * args.workers, "dask_shards_wall_s": round(wall6, 3),
                  "dask_shards_tasks_per_s": round(tasks / wall6, 2),
                  "dask_shards_scaling": round(wall1 / wall6, 2)})
        wall5 = run_shards(cli, manifest, os.path.join(tmp, "shards"), args.workers)
        r.update({"shards_wall_s": round(wall5, 3), "shards_tasks_per_s": round(tasks / wall5, 2),
                  "shards_scaling": round(wall1 / wall5, 2)})

        runs = [run_batch(cli, manifest, os.path.join(tmp, "one"), "--task", str(i))
                for i in range(tasks)]
        task_rss = sorted(run[1] for run in runs)
        r["task_process_wall_ms_median"] = round(
            1000 * sorted(run[0] for run in runs)[tasks // 2], 1)
        count = max(tasks, min(args.memory_tasks, int(dask_rate * args.memory_seconds)))
        repeated = repeated_manifest(lines, count, tmp)
        wall3, rss3, totals, _ = run_batch(cli, repeated, os.path.join(tmp, "repeated"))
        assert totals["done"] == count, totals
        workers_after_corpus = sorted(client.run(own_peak_rss_kb).values())
        wall4 = run_dask(client, cli, repeated, os.path.join(tmp, "repeated-dask"))[0]
        workers_after = sorted(client.run(own_peak_rss_kb).values())
        r.update({"task_peak_rss_kb_median": task_rss[len(task_rss) // 2],
                  "task_peak_rss_kb_max": task_rss[-1],
                  "memory_tasks": count, "memory_single_wall_s": round(wall3, 3),
                  "memory_single_peak_rss_kb": rss3,
                  "memory_single_peak_over_one_task": round(rss3 / task_rss[-1], 3),
                  "memory_dask_wall_s": round(wall4, 3),
                  "worker_peak_rss_kb_idle": workers_idle,
                  "worker_peak_rss_kb_after_corpus": workers_after_corpus,
                  "worker_peak_rss_kb_after_repeated": workers_after})
    r["load_average_1min_after"] = os.getloadavg()[0]
    print("corpus: %d tasks (55 wave pairs + 3 walk pairs), %d cores, load %.1f -> %.1f"
          % (r["tasks"], r["cores"], r["load_average_1min_before"], r["load_average_1min_after"]))
    print("one kosei-cli batch process: %.2f s, %.1f tasks/s (one core), peak RSS %d KiB, "
          "CPU %.1f ms a task" % (r["single_wall_s"], r["single_tasks_per_s"],
                                  r["single_peak_rss_kb"], r["single_cpu_ms_per_task"]))
    print("Dask, %d workers: %.2f s, %.1f tasks/s = %.1f per core; scaling %.2fx; CPU a task: "
          "%.1f ms in kosei-cli, %.1f ms in the worker"
          % (r["dask_workers"], r["dask_wall_s"], r["dask_tasks_per_s"],
             r["dask_tasks_per_s_per_core"], r["scaling"], r["dask_kosei_cpu_ms_per_task"],
             r["dask_worker_cpu_ms_per_task"]))
    print("Dask, %d workers, shards=%d: %.2f s, %.1f tasks/s; scaling %.2fx"
          % (r["dask_workers"], r["dask_shards"], r["dask_shards_wall_s"],
             r["dask_shards_tasks_per_s"], r["dask_shards_scaling"]))
    print("%d kosei-cli batch --shard I/%d processes side by side: %.2f s, %.1f tasks/s; "
          "scaling %.2fx" % (r["dask_workers"], r["dask_workers"], r["shards_wall_s"],
                             r["shards_tasks_per_s"], r["shards_scaling"]))
    print("kosei-cli batch --task I alone: median %.1f ms wall" % r["task_process_wall_ms_median"])
    print("one task (kosei-cli batch --task I): peak RSS median %d KiB, max %d KiB"
          % (r["task_peak_rss_kb_median"], r["task_peak_rss_kb_max"]))
    print("%d tasks in one kosei-cli batch process: %.1f s, peak RSS %d KiB = %.2f x one task's"
          % (r["memory_tasks"], r["memory_single_wall_s"], r["memory_single_peak_rss_kb"],
             r["memory_single_peak_over_one_task"]))
    print("the same %d tasks on Dask: %.1f s; worker processes' own peak RSS (KiB) idle %s, "
          "after the corpus %s, after %d tasks %s"
          % (r["memory_tasks"], r["memory_dask_wall_s"], r["worker_peak_rss_kb_idle"],
             r["worker_peak_rss_kb_after_corpus"], r["memory_tasks"],
             r["worker_peak_rss_kb_after_repeated"]))
    print(json.dumps(r))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
