"""Distributed mode: jobs run on Celery workers (Redis or RabbitMQ broker) instead of the embedded
executor. The job store (PostgreSQL, or SQLite on one machine) stays the source of truth; a queue
message carries only a job id. The task code is the embedded executor's: a spawned child runs
:func:`service.job_process.execute` (CUDA is never initialised in a forked process).

Recovery does not depend on the broker's redelivery (Redis redelivers an unacknowledged message only
after its visibility timeout, hours for GPU jobs): the API re-queues a running job whose heartbeat is
older than ``lease_s`` and sends it again; a late duplicate message finds the job taken and does nothing.
"""

from __future__ import annotations

import logging
import os
import socket
import time
from typing import Any

from celery import Celery

from service.executor import Executor
from service.job_process import MAX_ATTEMPTS
from service.settings import Settings
from service.store import JobError, JobStore, Status
from service.supervisor import JobProcess

log = logging.getLogger("sparis.distributed")
TASK = "sparis.run_job"


def make_celery(settings: Settings) -> Celery:
    """The Celery app, configured for hour-long jobs: late acks, one message at a time, redelivery on a
    lost worker, and a visibility timeout above the longest job, everywhere Celery reads one."""
    app = Celery("sparis", broker=settings.broker_url)
    transport: dict[str, Any] = {"visibility_timeout": int(settings.max_runtime_s + 3600)}
    if settings.broker_prefix:
        transport["global_keyprefix"] = settings.broker_prefix
    app.conf.update(
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,
        worker_concurrency=1,
        broker_transport_options=transport,
        result_backend=None,
        task_ignore_result=True,
        task_default_queue=settings.celery_queue,
        broker_connection_retry_on_startup=True,
        worker_cancel_long_running_tasks_on_connection_loss=False,
        worker_hijack_root_logger=False,
    )
    app.conf.result_backend_transport_options = dict(transport)

    @app.task(name=TASK, bind=True, acks_late=True)
    def run_job(task: Any, job_id: str) -> str | None:
        return run_claimed(settings, job_id, worker_name(task.request.hostname))

    return app


def worker_name(hostname: str | None) -> str:
    return f"celery:{hostname or socket.gethostname()}:{os.getpid()}"


def queue_for(settings: Settings, options: dict) -> str:
    """Jobs asking for a CUDA device go to the GPU queue; the rest to the CPU queue."""
    return (
        settings.gpu_queue if str(options.get("device", "auto")).startswith("cuda") else settings.celery_queue
    )


def run_claimed(settings: Settings, job_id: str, worker: str) -> str | None:
    """The task body: take the job if it is still queued, run it in a spawned child, watch it."""
    store = JobStore(settings.resolved_database_url())
    job = store.claim(worker, job_id)
    if job is None:
        log.info("job %s is not queued (taken, finished or deleted): nothing to do", job_id)
        return None
    store.log(job_id, f"started on {worker}")
    run = JobProcess(settings, job_id).start()
    while run.is_alive():
        run.join(0.5)
        run.police(store.get(job_id))
    return run.settle(store)


class CeleryExecutor(Executor):
    """The API side of distributed mode: sends queued jobs to the broker and re-queues lost ones.
    Stopping it loses nothing: the jobs keep running on the workers."""

    name = "sparis-dispatch"
    interval = 1.0

    def __init__(self, settings: Settings, store: JobStore):
        super().__init__(settings, store)
        self.celery = make_celery(settings)

    def busy(self) -> int:
        return self.store.count(Status.RUNNING)

    def tick(self) -> None:
        self.recover()
        self.dispatch()

    def dispatch(self) -> int:
        sent = 0
        for job in self.store.undispatched(time.time() - self.settings.redispatch_s):
            queue = queue_for(self.settings, job.options)
            self.celery.send_task(TASK, args=(job.id,), queue=queue)
            self.store.mark_dispatched(job.id)
            again = " again (still queued)" if job.dispatched else ""
            self.store.log(job.id, f"sent to queue {queue}{again}")
            sent += 1
        return sent

    def recover(self) -> None:
        """Running jobs whose heartbeat stopped (their worker died) go back to the queue."""
        for job in self.store.stale(time.time() - self.settings.lease_s):
            if job.crashes + 1 >= MAX_ATTEMPTS:
                message = f"the job's worker was lost {job.crashes + 1} times"
                self.store.crashed(job.id)
                self.store.finish(job.id, Status.FAILED, JobError("worker_lost", message))
                continue
            self.store.requeue(job.id, crashed=True)
            self.store.log(
                job.id,
                f"worker {job.worker} lost (no heartbeat for {self.settings.lease_s:.0f} s); queued again",
            )


def worker_main(settings: Settings, queues: list[str], hostname: str | None = None) -> None:
    """``sparis worker``: a solo-pool worker (one job at a time; the job itself runs in a spawned child)."""
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    JobStore(settings.resolved_database_url()).migrate()
    argv = ["worker", "--pool=solo", "--concurrency=1", "--loglevel=INFO", "-Q", ",".join(queues)]
    argv += ["--without-gossip", "--without-mingle", "--without-heartbeat"]
    if hostname:
        argv += ["--hostname", hostname]
    make_celery(settings).worker_main(argv)
