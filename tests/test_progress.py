"""The CLI's progress: plain lines off a terminal (never ``\\r``), throttled, resumes named, quiet."""

from __future__ import annotations

import io

from sparis.progress import Console


class Clock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def test_off_a_terminal_a_step_writes_plain_lines_every_few_seconds():
    out, clock = io.StringIO(), Clock()
    console = Console(out, every_s=5.0, tty=False, clock=clock)
    console.started("training")
    for i in range(1, 101):  # 100 iterations, 0.2 s each: 20 s
        clock.now = i * 0.2
        console.update("training", i, 100, f"loss {1 / i:.3f}", eta_s=(100 - i) * 0.2)
    console.finished("training", 20.0)
    lines = out.getvalue().splitlines()
    assert "\r" not in out.getvalue()
    assert lines[0] == "training: started"
    assert lines[1] == "training: 1/100  loss 1.000  eta 20 s"  # the first update at once
    # then one line per 5 s (iterations 26, 51, 76: 5.2 s, 10.2 s, 15.2 s), and the last
    assert [line.split()[1] for line in lines[2:-1]] == ["26/100", "51/100", "76/100", "100/100"]
    assert "eta" not in lines[-2]
    assert lines[-1] == "training: done in 20.0 s"


def test_a_resumed_step_says_from_where_and_quiet_says_nothing():
    out = io.StringIO()
    console = Console(out, tty=False, clock=Clock())
    console.started("training")
    console.update("training", 301, 700)
    assert out.getvalue().splitlines()[1:] == ["training: resuming at 300/700", "training: 301/700"]
    quiet = io.StringIO()
    console = Console(quiet, quiet=True, tty=False)
    console.started("matches")
    console.update("matches", 1, 3)
    console.finished("matches", 1.0)
    assert quiet.getvalue() == ""


def test_on_a_terminal_a_step_draws_one_bar():
    out = io.StringIO()
    console = Console(out, tty=True)
    console.started("matches")
    for i in range(1, 4):
        console.update("matches", i, 3)
    console.finished("matches", 2.0)
    text = out.getvalue()
    assert "\r" in text and "/3 [" in text  # a tqdm bar, redrawn in place
    assert text.rstrip().endswith("matches: done in 2.0 s")
