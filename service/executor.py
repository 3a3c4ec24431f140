"""The embedded executor: N slots, each job in its own spawned process (a crash or a cancel frees its
memory and its GPU; CUDA never sees a fork). Everything it knows is in the job store, so a restarted
server picks up where the old one died."""

from __future__ import annotations

import logging
import os
import socket
import threading

from service.settings import Settings
from service.store import JobStore, Status
from service.supervisor import JobProcess

log = logging.getLogger("sparis.executor")


class Executor:
    """What the API process drives: a thread that runs :meth:`tick` every ``interval`` seconds, or
    sooner after :meth:`notify`; a failing tick (a busy database, a broker hiccup) is logged and retried."""

    name = "sparis-executor"
    interval = 0.25

    def __init__(self, settings: Settings, store: JobStore):
        self.settings, self.store = settings, store
        self._wake = threading.Event()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    @property
    def slots(self) -> int:
        return self.settings.slots

    def start(self) -> None:
        self._thread = threading.Thread(target=self._loop, name=self.name, daemon=True)
        self._thread.start()

    def notify(self) -> None:
        self._wake.set()

    def stop(self, timeout: float = 10.0) -> None:
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join(timeout)

    def tick(self) -> None:
        raise NotImplementedError

    def _loop(self) -> None:
        while not self._stop.is_set():
            try:
                self.tick()
            except Exception:
                log.exception("%s loop", self.name)
            self._wake.wait(self.interval)
            self._wake.clear()


class EmbeddedExecutor(Executor):
    def __init__(self, settings: Settings, store: JobStore):
        super().__init__(settings, store)
        self.worker = f"embedded:{socket.gethostname()}:{os.getpid()}"
        self._running: dict[str, JobProcess] = {}

    def busy(self) -> int:
        return len(self._running)

    def start(self) -> None:
        self.reconcile()
        super().start()

    def reconcile(self) -> None:
        """Jobs left ``running`` by a server that died go back to the queue, in their original order."""
        for job in self.store.running():
            self.store.requeue(job.id)
            self.store.log(job.id, "server restarted: job queued again, resumes from its last finished stage")

    def stop(self, timeout: float = 10.0) -> None:
        """Stop the loop; running jobs are terminated and queued again (they resume on the next start)."""
        super().stop(timeout)
        for job_id, run in list(self._running.items()):
            run.stop()
            self.store.requeue(job_id)
            self.store.log(job_id, "server stopped: job queued again")
        self._running.clear()

    # --- the loop -----------------------------------------------------------------------------------

    def tick(self) -> None:
        self._reap()
        self._police()
        self._fill()

    def _fill(self) -> None:
        while len(self._running) < self.slots and not self._stop.is_set():
            if not self.store.count(Status.QUEUED):  # a read: no write transaction four times a second
                return
            job = self.store.claim(self.worker)
            if job is None:
                return
            run = JobProcess(self.settings, job.id).start()
            self._running[job.id] = run
            self.store.log(job.id, f"started on {self.worker} (pid {run.pid})")

    def _reap(self) -> None:
        for job_id, run in list(self._running.items()):
            if run.is_alive():
                continue
            del self._running[job_id]
            run.settle(self.store)

    def _police(self) -> None:
        """Terminate what was canceled and did not stop by itself, or ran past the runtime limit."""
        for job_id, run in self._running.items():
            run.police(self.store.get(job_id))
