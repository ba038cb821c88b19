"""The named episode-seed sets: disjoint ranges, one per use, so that no result is judged on a
seed anything was chosen on.

Every seed of the project belongs to at most one set (half-open ranges ``[start, stop)``):

==================  =====================  =====================================================
set                 seeds                  what draws from it
==================  =====================  =====================================================
``training``        0 .. 999,999           ``mrta train --seed S`` (its episodes ``S, S + 1, ...``,
                                           one per env copy, and the imitation teacher's); the
                                           small seeds of the tests, the examples and the paper
                                           reproductions (``configs/experiments/``); the earlier
                                           defaults of ``mrta tune`` (0-9, held out 100-109),
                                           on which ``learning/models/tuned/`` was tuned
``legacy``          1,000,000 .. 1,999,999 the shipped ``deadline_*`` models' evaluation
                                           (``learning/models/evaluation.yaml``: 1000000-1000015;
                                           ``generalisation.yaml``: 1000200-1000205) and curves
                                           (1000100-1000107), and the earlier defaults of
                                           ``mrta train``'s evaluation and ``mrta curve``: seen
                                           while those models were chosen, so no longer held out
``tuning``          2,000,000 .. 2,999,999 the trials of ``mrta tune`` and ``mrta tune-grid``
``world``           3,000,000 .. 3,999,999 the world's own parameters (the escape behaviour was
                                           chosen on the noise streams 3000003-3000022)
``selection``       4,000,000 .. 4,999,999 checkpoint selection (``mrta curve``), ``mrta train``'s
                                           evaluation, ``mrta tune``'s held-out seeds, and the
                                           choice of the best baseline of a grid cell
``evaluation``      5,000,000 .. 5,999,999 the final evaluation, 16 seeds per grid cell
                                           (``evaluation:0-15``); nothing is chosen on them
``audit``           7,000,000 .. 7,999,999 the world's audits, which choose nothing
                                           (``configs/experiments/traps.yaml``: 7000000-7000011;
                                           ``paired.yaml``: 7100000-7100015)
``tests``           9,000,000 .. 9,999,999 the tests' fresh seeds (noise streams 9100000-9100009)
==================  =====================  =====================================================

A seed argument of a command may name a set (:func:`parse_seeds`): ``selection`` (the set's
first :attr:`SeedSet.standard` seeds), ``selection:0-7`` (offsets into the set: seeds
4000000-4000007), ``evaluation:0,2,5``; or give seeds as before (``4000000-4000007``, ``0,1``).

>>> SEED_SETS["selection"].seeds(range(3))
[4000000, 4000001, 4000002]
>>> parse_seeds("evaluation:0-1", "--seeds")
[5000000, 5000001]
>>> set_of(2000005)
'tuning'
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

__all__ = ["SeedSet", "SEED_SETS", "SeedSetError", "set_of", "parse_seeds", "seeds_of"]

#: the largest seed (numpy's generators take any non-negative integer; CSV readers want int64)
MAX_SEED = 2**63 - 1


class SeedSetError(ValueError):
    """A seed argument that names no set, or offsets outside the set."""


@dataclass(frozen=True)
class SeedSet:
    """One named range of episode seeds ``[start, stop)``."""

    name: str
    start: int
    stop: int
    standard: int
    """How many seeds the bare name means (the set's first ``standard`` seeds)."""
    use: str
    """What draws from it (one line, for help texts and errors)."""

    @property
    def size(self) -> int:
        return self.stop - self.start

    def seeds(self, offsets: Iterable[int] | int | None = None) -> list[int]:
        """The seeds at ``offsets`` into the set (an int ``n``: the first ``n``; None: the
        first :attr:`standard`); :class:`SeedSetError` for an offset outside the set."""
        if offsets is None:
            offsets = self.standard
        if isinstance(offsets, int):
            offsets = range(offsets)
        out = []
        for i in offsets:
            if not 0 <= int(i) < self.size:
                raise SeedSetError(
                    f"offset {i} is outside the seed set '{self.name}' (offsets 0 .. "
                    f"{self.size - 1}: seeds {self.start} .. {self.stop - 1})"
                )
            out.append(self.start + int(i))
        return out

    def __contains__(self, seed: object) -> bool:
        return isinstance(seed, int) and self.start <= seed < self.stop

    def describe(self) -> str:
        return f"{self.name} ({self.start}-{self.stop - 1}: {self.use})"


_M = 1_000_000

#: every named set, in seed order (the ranges do not overlap: tests/test_seed_sets.py)
SEED_SETS: dict[str, SeedSet] = {
    s.name: s
    for s in (
        SeedSet("training", 0, _M, 10, "mrta train's episodes; tests' and paper runs' seeds"),
        SeedSet("legacy", _M, 2 * _M, 16, "the deadline_* models' evaluation and curves"),
        SeedSet("tuning", 2 * _M, 3 * _M, 10, "mrta tune and tune-grid trials"),
        SeedSet("world", 3 * _M, 4 * _M, 20, "the world's own parameters (escape behaviour)"),
        SeedSet("selection", 4 * _M, 5 * _M, 8, "curves, train's evaluation, tune's held-out"),
        SeedSet("evaluation", 5 * _M, 6 * _M, 16, "the final evaluation, 16 per grid cell"),
        SeedSet("audit", 7 * _M, 8 * _M, 12, "the world's audits (traps, paired)"),
        SeedSet("tests", 9 * _M, 10 * _M, 10, "the tests' fresh seeds"),
    )
}


def set_of(seed: int) -> str | None:
    """The name of the set ``seed`` belongs to (None: no set)."""
    for s in SEED_SETS.values():
        if seed in s:
            return s.name
    return None


def seeds_of(name: str, offsets: Iterable[int] | int | None = None) -> list[int]:
    """``SEED_SETS[name].seeds(offsets)``; :class:`SeedSetError` naming the sets for an unknown
    name."""
    if name not in SEED_SETS:
        raise SeedSetError(f"no seed set {name!r}; sets: {', '.join(SEED_SETS)}")
    return SEED_SETS[name].seeds(offsets)


def _allowed(max_count: int) -> str:
    return (
        "seeds like 0-9 or 0,1,2 (comma-separated integers and ranges), or a seed set: NAME (its "
        "standard seeds) or NAME:A-B / NAME:A,B (offsets into it), NAME one of "
        f"{', '.join(SEED_SETS)}; at most {max_count} seeds"
    )


def _int_list(text: str, option: str, whole: str, high: int, max_count: int) -> list[int]:
    parts = [p.strip() for p in text.split(",") if p.strip()]
    if not parts:
        raise SeedSetError(f"{option} {whole!r}: empty list; expected {_allowed(max_count)}")
    spans: list[tuple[int, int]] = []
    for part in parts:
        lo, dash, hi = part.partition("-") if not part.startswith("-") else ("", "", "")
        try:
            a, b = (int(lo), int(hi)) if dash else (int(part), int(part))
        except ValueError:
            raise SeedSetError(
                f"{option} {whole!r}: {part!r} is not an integer or a range; expected "
                f"{_allowed(max_count)}"
            ) from None
        if not (0 <= a <= b <= high):
            raise SeedSetError(
                f"{option} {whole!r}: {part!r} is out of range (0 .. {high}); expected "
                f"{_allowed(max_count)}"
            )
        spans.append((a, b))
    if sum(b - a + 1 for a, b in spans) > max_count:
        raise SeedSetError(f"{option} {whole!r}: too many seeds; expected {_allowed(max_count)}")
    return [v for a, b in spans for v in range(a, b + 1)]


def parse_seeds(text: str, option: str = "seeds", max_count: int = 10_000) -> list[int]:
    """The seeds a seed argument names (module docstring): ``NAME``, ``NAME:OFFSETS`` or
    explicit seeds; :class:`SeedSetError` naming ``option``, the value and what is allowed."""
    text = str(text).strip()
    name, colon, rest = text.partition(":")
    name = name.strip()
    if colon or (name and not name[0].isdigit()):
        if name not in SEED_SETS:
            raise SeedSetError(
                f"{option} {text!r}: {name!r} is not a seed set; expected {_allowed(max_count)}"
            )
        s = SEED_SETS[name]
        if not colon:
            if s.standard > max_count:  # pragma: no cover - every standard count is small
                raise SeedSetError(f"{option} {text!r}: too many seeds")
            return s.seeds()
        offsets = _int_list(rest, option, text, s.size - 1, max_count)
        return s.seeds(offsets)
    return _int_list(text, option, text, MAX_SEED, max_count)


def check_disjoint(sets: Sequence[SeedSet] | None = None) -> None:
    """Raise ``AssertionError`` if two sets overlap (the invariant the table above states)."""
    ordered = sorted(sets if sets is not None else SEED_SETS.values(), key=lambda s: s.start)
    for a, b in zip(ordered, ordered[1:], strict=False):
        assert a.start < a.stop <= b.start, f"seed sets {a.name} and {b.name} overlap"
