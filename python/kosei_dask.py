"""A kosei batch manifest run on dask.distributed: one Dask task per manifest task.

Every Dask task runs ``kosei-cli batch MANIFEST -o OUTDIR --task I`` in a child process, the same
task runner as a single-process ``kosei-cli batch MANIFEST -o OUTDIR`` (README "Corpus batches"):
the results are the same bytes, each task writes only its own folder ``OUTDIR/<id>/`` (its files
atomically, its record ``task.json`` last), a finished task is skipped when the manifest is run
again, and a failed task is recorded without stopping the others. Dask only decides where and when
each task runs; a task that Dask runs twice (a worker lost and its task rescheduled) does no harm.

    from dask.distributed import Client, LocalCluster
    import kosei_dask
    with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
        results = kosei_dask.run_manifest("waves.jsonl", "runs/waves", client)
    failed = [r.id for r in results if r.status != "ok"]

On a cluster (``Client("tcp://scheduler:8786")``) every worker needs this module on its Python
path, ``kosei-cli`` (the ``kosei_cli`` argument, or ``KOSEI_CLI`` / ``PATH`` on the worker), and
the manifest, its input files and OUTDIR at the same paths as the client (a shared file system):
the paths are made absolute on the client and sent as they are.

Only the standard library is imported here; ``run_manifest`` takes any object with Dask's
``Client.submit`` and ``Client.gather``.
"""
import dataclasses
import json
import os
import shutil
import socket
import subprocess
import time
import typing
import uuid

__all__ = ["ManifestTask", "TaskResult", "read_manifest", "locate_cli", "run_task",
           "run_shard", "run_manifest"]

RECORD_NAME = "task.json"


@dataclasses.dataclass(frozen=True)
class ManifestTask:
    """One task of a manifest: its index (counting from 0 over the non-blank lines, as
    ``kosei-cli batch --task`` counts), its ``id`` (its folder's name under OUTDIR) and its line
    number in the file (from 1)."""
    index: int
    id: str
    line: int


@dataclasses.dataclass
class TaskResult:
    """What one run of one manifest task did.

    ``run``: ``"done"`` (ran and succeeded), ``"skipped"`` (finished earlier, not run again) or
    ``"failed"``, as ``kosei-cli batch`` counted it. ``status``: the task's record's ``status``
    (``"ok"`` or ``"failed"``), or ``"no record"`` when kosei-cli wrote none (a manifest it
    refused as a whole, for example). ``error``: the record's error (``FILE:LINE: message``), or
    kosei-cli's standard error when there is no record, ``""`` when the task is ok. ``record``:
    ``OUTDIR/<id>/task.json`` as a dict (None when absent). ``returncode``: kosei-cli's exit code.
    ``wall_s``: the kosei-cli process's wall time, start-up included. ``worker``: ``host:pid`` of
    the process that ran it.
    """
    index: int
    id: str
    run: str
    status: str
    error: str
    record: typing.Optional[dict]
    returncode: int
    wall_s: float
    worker: str


def read_manifest(manifest):
    """The tasks of the manifest file ``manifest`` in order, as ``ManifestTask`` values.

    Lines holding only white space are not tasks. Reads only each line's ``id``; everything else
    is checked by kosei-cli when the task runs. Raises ``ValueError`` naming ``FILE:LINE`` for a
    line that is not a JSON object with a string ``id``, and ``OSError`` when the file cannot be
    read.
    """
    tasks = []
    with open(manifest, encoding="utf-8") as f:
        for number, text in enumerate(f, start=1):
            if not text.strip():
                continue
            try:
                entry = json.loads(text)
            except json.JSONDecodeError as e:
                raise ValueError("%s:%d: not JSON: %s" % (manifest, number, e)) from None
            if not isinstance(entry, dict) or not isinstance(entry.get("id"), str):
                raise ValueError("%s:%d: a task needs a string \"id\"" % (manifest, number))
            tasks.append(ManifestTask(len(tasks), entry["id"], number))
    return tasks


def locate_cli(kosei_cli=None):
    """The absolute path of the kosei-cli executable: ``kosei_cli`` when given, else the
    environment variable ``KOSEI_CLI``, else ``kosei-cli`` on ``PATH``. Raises
    ``FileNotFoundError`` when that is not an executable file."""
    name = kosei_cli or os.environ.get("KOSEI_CLI") or "kosei-cli"
    path = shutil.which(name)
    if path is None:
        raise FileNotFoundError("kosei-cli not found (as '%s'): pass kosei_cli or set KOSEI_CLI"
                                % name)
    return os.path.abspath(path)


def _read_record(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def run_task(manifest, outdir, index, task_id, kosei_cli=None):
    """Runs task ``index`` (whose id is ``task_id``) of ``manifest`` into ``outdir/<task_id>/``
    with ``kosei-cli batch manifest -o outdir --task index`` (kosei-cli located by
    ``locate_cli(kosei_cli)`` in this process) and returns a ``TaskResult``.

    A task that fails, or that kosei-cli refuses, is a result with ``run == "failed"``, never an
    exception; only a kosei-cli that cannot be found or started raises (``OSError``). This is the
    function each Dask task calls; it also runs on its own, without Dask.
    """
    cli = locate_cli(kosei_cli)
    start = time.monotonic()
    done = subprocess.run([cli, "batch", manifest, "-o", outdir, "--task", str(index)],
                          stdin=subprocess.DEVNULL, capture_output=True, text=True,
                          errors="replace")
    wall = time.monotonic() - start
    code, out, err = done.returncode, done.stdout, done.stderr
    try:
        totals = json.loads(out.strip().splitlines()[-1])
    except (IndexError, ValueError):
        totals = {}
    if totals.get("selected") != 1:
        # kosei-cli refused the command line or the manifest before reaching the task: any
        # record in the task's folder is not from this run.
        return TaskResult(index, task_id, "failed", "no record", err.strip(), None, code, wall,
                          _worker_name())
    run = "done" if totals.get("done") else "skipped" if totals.get("skipped") else "failed"
    record = _read_record(os.path.join(outdir, task_id, RECORD_NAME))
    if record is None or record.get("index") != index or \
            (run != "failed") != (record.get("status") == "ok"):
        # No record, or one left by an earlier run (this run could not write its own).
        status, error, record = "no record", err.strip(), None
    else:
        status, error = record.get("status", ""), record.get("error", "")
    return TaskResult(index, task_id, run, status, error, record, code, wall, _worker_name())


def run_shard(manifest, outdir, shard, shards, tasks, kosei_cli=None):
    """Runs shard ``shard`` of ``shards`` of ``manifest`` into ``outdir`` with one ``kosei-cli
    batch manifest -o outdir --shard shard/shards`` process (the tasks whose index % shards ==
    shard, one after another) and returns a ``TaskResult`` for each of them, in index order.

    ``tasks``: the manifest's ``ManifestTask`` list (``read_manifest``). Each result is read from
    the task's record: ``run`` is ``"done"`` for an ``ok`` record this run wrote (its file is newer
    than the run's start), ``"skipped"`` for an older ``ok`` record (finished earlier) and
    ``"failed"`` otherwise; ``returncode`` and ``wall_s`` are the shard process's, shared by its
    tasks. A manifest kosei-cli refuses as a whole gives every task of the shard ``run ==
    "failed"``, ``status == "no record"`` and kosei-cli's standard error. Raises like
    ``run_task`` only when kosei-cli cannot be found or started.
    """
    cli = locate_cli(kosei_cli)
    mine = [t for t in tasks if t.index % shards == shard]
    started_ns = time.time_ns()
    start = time.monotonic()
    done = subprocess.run([cli, "batch", manifest, "-o", outdir, "--shard",
                           "%d/%d" % (shard, shards)], stdin=subprocess.DEVNULL,
                          capture_output=True, text=True, errors="replace")
    wall = time.monotonic() - start
    try:
        totals = json.loads(done.stdout.strip().splitlines()[-1])
    except (IndexError, ValueError):
        totals = {}
    worker = _worker_name()
    if totals.get("selected") != len(mine):
        return [TaskResult(t.index, t.id, "failed", "no record", done.stderr.strip(), None,
                           done.returncode, wall, worker) for t in mine]
    results = []
    for t in mine:
        path = os.path.join(outdir, t.id, RECORD_NAME)
        record = _read_record(path)
        if record is None or record.get("index") != t.index:
            results.append(TaskResult(t.index, t.id, "failed", "no record", done.stderr.strip(),
                                      None, done.returncode, wall, worker))
            continue
        status = record.get("status", "")
        fresh = os.stat(path).st_mtime_ns >= started_ns
        run = "failed" if status != "ok" else "done" if fresh else "skipped"
        results.append(TaskResult(t.index, t.id, run, status, record.get("error", ""), record,
                                  done.returncode, wall, worker))
    return results


def _worker_name():
    return "%s:%d" % (socket.gethostname(), os.getpid())


def run_manifest(manifest, outdir, client, kosei_cli=None, indices=None, shards=None):
    """Runs the tasks of the manifest file ``manifest`` into ``outdir`` on the Dask ``client``,
    one Dask task (``run_task``) per manifest task, and returns their ``TaskResult`` values in
    manifest order once all have finished.

    ``shards``: instead, ``shards`` Dask tasks (``run_shard``), each one kosei-cli process running
    every shards-th task: for corpora of short tasks, where starting one kosei-cli process per
    task costs more than the task (README "Performance": 25 ms a process against 12 ms of
    analysis for a pair of wave takes). Use a few shards per worker. Not with ``indices``.

    ``indices``: the task indices to run (default: every task); an index beyond the end raises
    ``IndexError`` before anything is submitted. ``kosei_cli``: the executable's path on the
    workers (default: ``KOSEI_CLI`` or ``PATH`` there). ``manifest`` and ``outdir`` are made
    absolute here; ``outdir`` is created. Finished tasks come back ``run == "skipped"``; failed
    tasks are results, not exceptions. A worker that cannot start kosei-cli raises its error here.
    The manifest and the input files are never written; only ``outdir/<id>/`` folders are.
    """
    manifest = os.path.abspath(manifest)
    outdir = os.path.abspath(outdir)
    tasks = read_manifest(manifest)
    if shards is not None:
        if indices is not None:
            raise ValueError("run_manifest takes indices or shards, not both")
        if not isinstance(shards, int) or shards < 1:
            raise ValueError("shards must be a whole number >= 1, got %r" % (shards,))
        os.makedirs(outdir, exist_ok=True)
        run_key = uuid.uuid4().hex[:12]
        futures = [client.submit(run_shard, manifest, outdir, i, shards, tasks, kosei_cli,
                                 key="kosei-shard-%s-%d-of-%d" % (run_key, i, shards))
                   for i in range(min(shards, max(len(tasks), 1)))]
        return sorted((r for part in client.gather(futures) for r in part),
                      key=lambda r: r.index)
    if indices is None:
        chosen = tasks
    else:
        chosen = []
        for i in indices:
            if not 0 <= i < len(tasks):
                raise IndexError("task %d is beyond the end: %s has %d tasks"
                                 % (i, manifest, len(tasks)))
            chosen.append(tasks[i])
    os.makedirs(outdir, exist_ok=True)
    # Unique keys: a second run of the same manifest must run again (kosei-cli decides what to
    # skip), not return results Dask still holds from the first.
    run_key = uuid.uuid4().hex[:12]
    futures = [client.submit(run_task, manifest, outdir, t.index, t.id, kosei_cli,
                             key="kosei-task-%s-%d-%s" % (run_key, t.index, t.id))
               for t in chosen]
    return client.gather(futures)
