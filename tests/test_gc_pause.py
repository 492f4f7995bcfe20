"""The search's pause of the cyclic garbage collector (sap.mcts.gc_paused)."""

from __future__ import annotations

import gc
import weakref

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


def test_cyclic_garbage_of_a_search_is_collected_within_full_gc_every_searches() -> None:
    with gc_paused():
        a, b = _Cell(), _Cell()
        a.other, b.other = b, a
        ref = weakref.ref(a)
        del a, b
    searches = 1
    while gc.get_freeze_count():  # frozen after the search: a collection does not see it
        gc.collect()
        assert ref() is not None
        with gc_paused():
            pass
        searches += 1
    assert searches <= FULL_GC_EVERY
    gc.collect()
    assert ref() is None
