"""Where points run: a local process pool (the default, all cores) or a Dask cluster (one
address for many machines, or a local cluster started for the sweep).

A backend maps a picklable, importable function over items and yields each item once, as it
finishes, with its value or its error; the caller never sees an item twice or loses one:

- a function that raises is run again, up to ``retries`` more times, then reported failed;
- a worker process that dies takes down the local pool with every point in flight, and the
  pool cannot say which point killed it. All of them are run again, one at a time, so that
  a second death is charged to the point that caused it and its bystanders are not blamed;
- on Dask the scheduler itself reruns the tasks of a dead worker and gives up on a task that
  killed ``allowed-failures`` + 1 workers (``KilledWorker``). The local cluster is started
  with ``allowed-failures = retries`` so both backends try a killer point equally often,
  and with one task per worker thread at a time so that only the killer is blamed; a remote
  scheduler keeps its own settings.

Results do not depend on the backend: every item is computed by the same function from the
item alone.

Dask moves tasks and results as pickles: whoever can talk to the scheduler or be its worker
can run code in this process. A ``tls://`` scheduler is reached with certificates
(``TlsFiles``: the CA that signed the cluster's certificates, and this client's own), the
local cluster listens on 127.0.0.1 with TLS and certificates made for the run, and a plain
``tcp://`` scheduler is for a trusted network only (docs/security.md).

Dask is imported only when a Dask backend is made.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any, Generic, Protocol, TypeVar

T = TypeVar("T")
DEFAULT_RETRIES = 2


@dataclass(frozen=True)
class Done(Generic[T]):
    """One item finished: ``value`` when ``error`` is None, else the last error seen.
    ``attempts`` counts the runs charged to it."""

    item: T
    value: Any
    error: str | None
    attempts: int

    @property
    def ok(self) -> bool:
        return self.error is None


class Backend(Protocol):
    @property
    def description(self) -> str: ...
    @property
    def workers(self) -> int: ...
    def run(
        self, fn: Callable[[T], Any], items: Sequence[T], *, key: Callable[[T], str], retries: int
    ) -> Iterator[Done[T]]: ...
    def close(self) -> None: ...
    def prepare(self, warm: Callable[..., None], *args: Any) -> None:
        """Get the workers ready while the caller does other work: each runs ``warm(*args)``
        once before its first item (best effort; a backend may do nothing)."""
        ...


def _error(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"


def all_cores() -> int:
    """The cores this process may use (the affinity mask, where the platform has one)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def _noop() -> None:
    """A task that only makes the pool start a worker process."""


def _warm_worker(warm: Callable[..., None], args: tuple) -> None:
    """A worker's initializer. An error would break the whole pool, so it is dropped: the
    points that meet the same problem report it themselves."""
    try:
        warm(*args)
    except Exception:  # noqa: BLE001 - see above
        pass


class LocalPool:
    """A pool of ``workers`` processes on this machine (default: all cores). Processes are
    spawned, not forked, so a worker starts from a clean interpreter as a Dask worker does,
    whatever threads the parent runs (a progress bar, say).

    A worker's start-up (its interpreter, the imports, loading the compiled kernels) costs
    about a second, more than a short match: ``prepare`` starts every worker at once, each
    warming up while the parent still expands and checks the sweep, and the workers then
    serve every item of every ``run`` until ``close`` (or a worker death) ends the pool."""

    def __init__(self, workers: int | None = None) -> None:
        if workers is not None and workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self._workers = workers or all_cores()
        self._pool: ProcessPoolExecutor | None = None
        self._warm: tuple[Callable[..., None], tuple] | None = None

    @property
    def workers(self) -> int:
        return self._workers

    @property
    def description(self) -> str:
        return f"local process pool, {self._workers} worker{'s' * (self._workers != 1)}"

    def _fresh_pool(self) -> ProcessPoolExecutor:
        if self._pool is None:
            ctx = multiprocessing.get_context("spawn")
            init = {} if self._warm is None else {"initializer": _warm_worker,
                                                  "initargs": self._warm}  # fmt: skip
            self._pool = ProcessPoolExecutor(self._workers, mp_context=ctx, **init)
        return self._pool

    def prepare(self, warm: Callable[..., None], *args: Any) -> None:
        """Start every worker now, each running ``warm(*args)`` first (and so will any
        worker of a pool started afresh after a death). A pool already running is kept."""
        self._warm = (warm, args)
        if self._pool is not None:
            return
        pool = self._fresh_pool()
        for _ in range(self._workers):  # each submit starts one more process, up to workers
            pool.submit(_noop)

    def _drop_pool(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None

    def run(
        self, fn: Callable[[T], Any], items: Sequence[T], *, key: Callable[[T], str], retries: int
    ) -> Iterator[Done[T]]:
        del key  # futures name nothing here
        pending: deque[int] = deque(range(len(items)))
        suspects: deque[int] = deque()  # in flight when a worker died: rerun one at a time
        attempts = [0] * len(items)
        inflight: dict[Future, int] = {}
        try:
            while pending or suspects or inflight:
                pool = self._fresh_pool()
                queue = suspects if suspects else pending
                try:
                    if suspects:
                        if not inflight:
                            i = suspects.popleft()
                            inflight[pool.submit(fn, items[i])] = i
                    else:
                        # No more in flight than workers: a queued item is never a bystander.
                        while pending and len(inflight) < self._workers:
                            i = pending.popleft()
                            inflight[pool.submit(fn, items[i])] = i
                except BrokenProcessPool:
                    # A worker died since the last round: the item not submitted goes back,
                    # uncharged; those in flight come back from wait() as victims.
                    queue.appendleft(i)
                    if not inflight:
                        self._drop_pool()
                        continue
                finished, _ = wait(inflight, return_when=FIRST_COMPLETED)
                victims: list[int] = []
                for f in finished:
                    i = inflight.pop(f)
                    try:
                        value = f.result()
                    except BrokenProcessPool:
                        victims.append(i)
                    except Exception as exc:
                        attempts[i] += 1
                        if attempts[i] > retries:
                            yield Done(items[i], None, _error(exc), attempts[i])
                        else:
                            pending.appendleft(i)
                    else:
                        attempts[i] += 1
                        yield Done(items[i], value, None, attempts[i])
                if not victims:
                    continue
                # Every future still in flight dies with the pool.
                victims.extend(inflight.values())
                inflight.clear()
                self._drop_pool()
                if len(victims) > 1:
                    suspects.extend(victims)  # not charged: any one of them may be innocent
                    continue
                (i,) = victims  # it ran alone, so it killed its worker
                attempts[i] += 1
                if attempts[i] > retries:
                    yield Done(items[i], None, f"worker process died while running it "
                               f"({attempts[i]} times)", attempts[i])  # fmt: skip
                else:
                    suspects.appendleft(i)
        finally:
            self._drop_pool()

    def close(self) -> None:
        self._drop_pool()

    def __enter__(self) -> LocalPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@dataclass(frozen=True)
class TlsFiles:
    """PEM files for a ``tls://`` scheduler; all None: Dask's own configuration
    (``distributed.comm.tls.ca-file``, ``.client.cert``, ``.client.key``)."""

    ca_file: str | None = None
    cert: str | None = None
    key: str | None = None

    @property
    def given(self) -> bool:
        return any(f is not None for f in (self.ca_file, self.cert, self.key))


def remote_security(address: str, tls: TlsFiles) -> Any:
    """The ``distributed.security.Security`` to reach the scheduler at ``address``; raises
    ValueError for certificates given to a plain address or missing for a tls:// one."""
    from distributed.security import Security

    scheme = address.partition("://")[0] if "://" in address else "tcp"
    if scheme != "tls":
        if tls.given:
            raise ValueError(f"certificates are for a tls:// scheduler, not {address}")
        return None
    if tls.given:
        missing = [n for n, f in (("CA", tls.ca_file), ("certificate", tls.cert),
                                  ("key", tls.key)) if f is None]  # fmt: skip
        if missing:
            raise ValueError(f"a tls:// scheduler needs the {', '.join(missing)} file too")
        for f in (tls.ca_file, tls.cert, tls.key):
            if not os.path.isfile(f or ""):
                raise ValueError(f"{f}: no such file")
        return Security(tls_ca_file=tls.ca_file, tls_client_cert=tls.cert,
                        tls_client_key=tls.key, require_encryption=True)  # fmt: skip
    security = Security(require_encryption=True)  # the Dask configuration's files
    if not (security.tls_ca_file and security.tls_client_cert):
        raise ValueError("a tls:// scheduler needs --tls-ca-file, --tls-cert and --tls-key "
                         "(or distributed.comm.tls.* in the Dask configuration)")  # fmt: skip
    return security


def run_security() -> Any:
    """A self-signed certificate made for this run only, for every member of the local
    cluster: a process on this machine that does not hold it cannot join or talk to it."""
    from distributed.security import Security

    try:
        return Security.temporary()
    except ImportError:
        raise ValueError(
            "the local cluster needs the `cryptography` package for its TLS certificates: "
            "pip install 'nbplaybook[tls]'"
        ) from None


class DaskBackend:
    """A Dask distributed cluster: the scheduler at ``address`` (``tls://HOST:PORT`` with
    ``tls`` certificates, or ``tcp://`` on a trusted network; every worker needs this project
    installed and the scenario files at the same paths), or, with ``local_workers``, a
    cluster of that many single-threaded worker processes started here on 127.0.0.1 with TLS,
    and closed with the backend."""

    def __init__(
        self,
        address: str | None = None,
        *,
        local_workers: int | None = None,
        retries: int = DEFAULT_RETRIES,
        tls: TlsFiles = TlsFiles(),
    ) -> None:
        if (address is None) == (local_workers is None):
            raise ValueError("give either a scheduler address or a number of local workers")
        import dask
        from dask.distributed import Client, LocalCluster

        self._cluster = None
        if address is not None:
            security = remote_security(address, tls)
            self._client = Client(address, timeout="30s", security=security)
            self._where = address
        else:
            if local_workers is None or local_workers < 1:
                raise ValueError(f"local_workers must be >= 1, got {local_workers}")
            # One task per worker thread at a time: a dead worker then takes only the task
            # that killed it into its count of suspicious deaths, not a queued bystander.
            settings = {
                "distributed.scheduler.allowed-failures": retries,
                "distributed.scheduler.worker-saturation": 1.0,
            }
            security = run_security()
            with dask.config.set(settings):
                self._cluster = LocalCluster(
                    n_workers=local_workers, threads_per_worker=1, processes=True,
                    dashboard_address=None, host="127.0.0.1", protocol="tls://",
                    security=security, silence_logs=logging.ERROR,
                )  # fmt: skip
            try:
                self._client = Client(self._cluster)
            except BaseException:
                self._cluster.close()
                raise
            self._where = f"local cluster of {local_workers}"

    @property
    def workers(self) -> int:
        info = self._client.scheduler_info()
        return sum(w.get("nthreads", 1) for w in info.get("workers", {}).values()) or 1

    def prepare(self, warm: Callable[..., None], *args: Any) -> None:
        """Nothing: Dask workers outlive a task, so each pays its start-up once anyway, and a
        remote cluster's workers may be busy with another client's work."""

    @property
    def address(self) -> str:
        """The scheduler's address as the client reached it (scheme, host and port)."""
        return self._client.scheduler.address

    @property
    def description(self) -> str:
        return f"Dask, {self._where} ({self.workers} worker threads)"

    def run(
        self, fn: Callable[[T], Any], items: Sequence[T], *, key: Callable[[T], str], retries: int
    ) -> Iterator[Done[T]]:
        from dask.distributed import as_completed

        try:
            from distributed.scheduler import KilledWorker
        except ImportError:  # moved between versions
            from distributed import KilledWorker  # type: ignore[no-redef]

        attempts = [0] * len(items)

        def submit(i: int):
            # Each attempt gets its own key: a key Dask saw fail would give back the failure.
            return self._client.submit(
                fn, items[i], key=f"sweep-{key(items[i])}-{attempts[i]}", pure=False
            )

        futures = {submit(i): i for i in range(len(items))}
        queue = as_completed(list(futures))
        try:
            for f in queue:
                i = futures.pop(f)
                attempts[i] += 1
                if f.status == "finished":
                    value = f.result()
                    f.release()
                    yield Done(items[i], value, None, attempts[i])
                    continue
                exc = f.exception()
                f.release()
                if isinstance(exc, KilledWorker):
                    yield Done(items[i], None, f"worker process died while running it: {_error(exc)}",
                               attempts[i])  # fmt: skip
                elif attempts[i] > retries:
                    yield Done(items[i], None, _error(exc), attempts[i])
                else:
                    g = submit(i)
                    futures[g] = i
                    queue.add(g)
        finally:
            for f in futures:
                f.cancel()

    def close(self) -> None:
        try:
            self._client.close()
        finally:
            if self._cluster is not None:
                self._cluster.close()

    def __enter__(self) -> DaskBackend:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
