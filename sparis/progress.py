"""Progress of long steps as people read it: a bar on a terminal (tqdm), one plain line every few
seconds anywhere else (a log file reads line by line, never ``\\r``-joined), nothing when quiet."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import IO, Any

from tqdm import tqdm

#: seconds between two plain lines of the same step
EVERY_S = 5.0


class Console:
    """What the CLI reports: ``started(step)``, ``update(step, done, total, text)``, ``finished(step, s)``
    and ``note(text)``. On a terminal each step draws a bar; elsewhere a step's first update, then at
    most one every ``every_s`` seconds, and its last are plain lines."""

    def __init__(
        self,
        stream: IO[str] | None = None,
        quiet: bool = False,
        every_s: float = EVERY_S,
        tty: bool | None = None,
        clock: Callable[[], float] = time.monotonic,
    ):
        self.stream = stream or sys.stderr
        self.quiet, self.every_s, self.clock = quiet, every_s, clock
        self.tty = self.stream.isatty() if tty is None else tty
        self._bar: tqdm | None = None
        self._step: str | None = None
        self._seen = False  # an update of this step came
        self._last = -float("inf")  # when its last plain line was written

    def note(self, text: str) -> None:
        if self.quiet:
            return
        if self._bar is not None:
            self._bar.write(text, file=self.stream)
        else:
            print(text, file=self.stream, flush=True)

    def started(self, step: str) -> None:
        self._begin(step)
        self.note(f"{step}: started")

    def update(self, step: str, done: int, total: int, text: str = "", eta_s: float | None = None) -> None:
        if self.quiet:
            return
        if step != self._step:
            self._begin(step)
        if not self._seen:
            self._seen = True
            if done > 1:  # a step that resumes says from where
                self.note(f"{step}: resuming at {done - 1}/{total}")
        if self.tty:
            self._draw(step, done, total, text)
            return
        now = self.clock()
        if done >= total or now - self._last >= self.every_s:
            self._last = now
            eta = f"  eta {eta_s:.0f} s" if eta_s is not None and done < total else ""
            self.note(f"{step}: {done}/{total}{f'  {text}' if text else ''}{eta}")

    def finished(self, step: str, seconds: float) -> None:
        self._begin(None)
        self.note(f"{step}: done in {seconds:.1f} s")

    def _begin(self, step: str | None) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None
        self._step, self._seen, self._last = step, False, -float("inf")

    def _draw(self, step: str, done: int, total: int, text: str) -> None:
        if self._bar is None:
            self._bar = tqdm(total=total, initial=done - 1, desc=step, file=self.stream, leave=False)
        self._bar.update(done - self._bar.n)
        if text:
            self._bar.set_postfix_str(text, refresh=False)

    # --- adapters for the pipeline's callbacks -------------------------------------------------------

    def pipeline_progress(self, p: Any) -> None:
        """``reconstruct(progress=...)``: a :class:`~sparis.engine.trainer.Progress`."""
        step = f"{p.stage} (warm start)" if getattr(p, "phase", "") == "warm_start" else p.stage
        loss = f"loss {p.losses['total']:.4f}" if "total" in p.losses else ""
        self.update(step, p.iteration, p.total, loss, p.eta_s)

    def pairs(self, step: str) -> Callable[[int, int], None]:
        """A ``(done, total)`` callback (matching's)."""
        return lambda done, total: self.update(step, done, total)
