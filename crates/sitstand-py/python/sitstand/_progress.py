"""Progress callbacks: a callable ``progress(done, total)``, or a ``tqdm`` bar (anything with
``update`` and ``n``), whose total is set from the run's and which is moved to ``done``."""

from __future__ import annotations

from typing import Any, Callable, Optional


def callback(progress: Any) -> Optional[Callable[[int, int], None]]:
    """The ``(done, total)`` callable for a ``progress=`` argument (``None`` stays ``None``)."""
    if progress is None:
        return None
    if hasattr(progress, "update") and hasattr(progress, "n"):
        bar = progress

        def move(done: int, total: int) -> None:
            if bar.total != total:
                bar.total = total
                if hasattr(bar, "refresh"):
                    bar.refresh()
            bar.update(done - bar.n)

        return move
    if callable(progress):
        return progress
    raise TypeError("progress must be a callable (done, total) or a tqdm progress bar")
