"""The search's pause of the cyclic garbage collector (sap.mcts.gc_paused)."""

from __future__ import annotations

import gc
import weakref

import pytest

from sapcosim.sap import mcts
from sapcosim.sap.mcts import FULL_GC_EVERY, gc_paused


class _Cell:
    """An object that can sit in a reference cycle and be watched by a weak reference."""

    other: _Cell | None = None


def test_pause_nests_and_restores() -> None:
    assert gc.isenabled()
    with gc_paused():
        assert not gc.isenabled()
        with gc_paused():
            assert not gc.isenabled()
        assert not gc.isenabled()  # the inner search leaves the outer pause alone
    assert gc.isenabled()


def test_pause_keeps_a_disabled_collector_disabled() -> None:
    gc.disable()
    try:
        with gc_paused():
            pass
        assert not gc.isenabled()
    finally:
        gc.enable()


def test_cyclic_garbage_of_a_search_is_freed_by_a_later_search(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(mcts._Collector, "last_s", 0.0)  # as if the last full collection was free
    with gc_paused():
        a, b = _Cell(), _Cell()
        a.other, b.other = b, a
        ref = weakref.ref(a)
        del a, b
    for _ in range(FULL_GC_EVERY):  # no explicit collection: the searches see to it
        with gc_paused():
            pass
    assert ref() is None


def test_a_frozen_cycle_survives_a_collection() -> None:
    with gc_paused():
        a, b = _Cell(), _Cell()
        a.other, b.other = b, a
        ref = weakref.ref(a)
        del a, b
    if gc.get_freeze_count():  # frozen (not this search's turn to collect)
        gc.collect()
        assert ref() is not None


def test_an_exception_in_a_search_restores_the_collector() -> None:
    try:
        with gc_paused():
            raise RuntimeError("search failed")
    except RuntimeError:
        pass
    assert gc.isenabled()
