"""The error of the sweep runner."""

from __future__ import annotations

__all__ = ["CompareError"]


class CompareError(RuntimeError):
    """The sweep was refused or stopped: existing results, a damaged results file, a failed
    episode, a missing backend. The message says what to do; nothing was half-written."""
