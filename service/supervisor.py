"""One job's process and the rules that stop it, for both executors (embedded and Celery).

The child is spawned (CUDA never sees a fork) and runs :func:`service.job_process.child_main`. A
requested cancel (or a deleted job) gets ``cancel_grace_s`` to stop by itself at its next check, then
is terminated; a job past ``max_runtime_s`` is terminated at once and fails with ``runtime_exceeded``;
a terminated child still alive after :data:`KILL_AFTER_S` is killed. :meth:`JobProcess.settle` then
decides the job's fate from its exit.
"""

from __future__ import annotations

import multiprocessing
import time

from service.job_process import child_main, settle
from service.settings import Settings
from service.store import Job, JobStore

#: Seconds a terminated job process gets before it is killed.
KILL_AFTER_S = 5.0


class JobProcess:
    def __init__(self, settings: Settings, job_id: str):
        self.settings, self.job_id = settings, job_id
        self.process = multiprocessing.get_context("spawn").Process(
            target=child_main,
            args=(settings.model_dump(mode="json"), job_id),
            name=f"sparis-job-{job_id[:8]}",
            daemon=False,
        )
        self.started = time.monotonic()
        self.cancel_seen: float | None = None
        self.terminated: float | None = None
        self.overtime = False

    def start(self) -> JobProcess:
        self.process.start()
        self.started = time.monotonic()
        return self

    @property
    def pid(self) -> int | None:
        return self.process.pid

    def is_alive(self) -> bool:
        return self.process.is_alive()

    def police(self, job: Job | None, now: float | None = None) -> None:
        """Apply the stop rules, given the job's current row (None: deleted)."""
        now = time.monotonic() if now is None else now
        if job is None:
            self.cancel_seen = self.cancel_seen or now
        elif not self.overtime and now - self.started > self.settings.max_runtime_s:
            self.overtime = True  # no cooperative stop: the job fails with runtime_exceeded
            self._terminate(now)
            return
        elif job.cancel_requested and self.cancel_seen is None:
            self.cancel_seen = now
        if self.terminated is not None:
            if now - self.terminated > KILL_AFTER_S and self.process.is_alive():
                self.process.kill()
        elif self.cancel_seen is not None and now - self.cancel_seen >= self.settings.cancel_grace_s:
            self._terminate(now)

    def _terminate(self, now: float) -> None:
        self.process.terminate()
        self.terminated = now

    def stop(self) -> None:
        """Terminate now (the server is stopping), kill if it lingers."""
        self.process.terminate()
        self.process.join(KILL_AFTER_S)
        if self.process.is_alive():
            self.process.kill()
            self.process.join(KILL_AFTER_S)

    def join(self, timeout: float | None = None) -> None:
        self.process.join(timeout)

    def settle(self, store: JobStore) -> str | None:
        """After the process exited: the job's final status (or queued again), see :func:`settle`."""
        self.process.join()
        return settle(store, self.settings, self.job_id, self.process.exitcode, self.overtime)
