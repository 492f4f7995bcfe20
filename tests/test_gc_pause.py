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
    for _ in range(FULL_GC_EVERY - 1):  # no explicit collection: the searches must see to it
        with gc_paused():
            pass
    assert ref() is None


def test_a_frozen_cycle_survives_a_collection_until_its_turn() -> None:
    for _ in range(FULL_GC_EVERY):  # start right after a full collection
        with gc_paused():
            pass
        if gc.get_freeze_count() == 0:
            break
    with gc_paused():
        a, b = _Cell(), _Cell()
        a.other, b.other = b, a
        ref = weakref.ref(a)
        del a, b
    gc.collect()  # frozen: a full collection does not see it
    assert ref() is not None
