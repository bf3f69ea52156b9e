"""SharedSetting: applied by the first block in, restored by the last one out, across nesting, threads and errors."""

import threading

import pytest

from mjshift.simulate.shared_setting import SharedSetting


def make():
    state = {"value": "user's", "applied": 0}

    def apply():
        state["applied"] += 1
        previous, state["value"] = state["value"], "ours"
        return previous

    def restore(previous):
        state["value"] = previous

    return SharedSetting(apply, restore), state


def test_nested_blocks_apply_once_and_restore_after_the_outermost():
    setting, state = make()
    with setting.held():
        assert state["value"] == "ours"
        with setting.held():
            assert state["value"] == "ours"
        assert state["value"] == "ours"  # the outer block still holds it
    assert state == {"value": "user's", "applied": 1}


def test_an_error_in_the_block_still_restores():
    setting, state = make()
    with pytest.raises(RuntimeError):
        with setting.held():
            raise RuntimeError("boom")
    assert state["value"] == "user's"
    with setting.held():  # and it can be held again
        assert state["value"] == "ours"
    assert state == {"value": "user's", "applied": 2}


def test_threads_share_one_application():
    setting, state = make()
    inside, release = threading.Barrier(5), threading.Event()

    def block():
        with setting.held():
            inside.wait()
            release.wait()

    threads = [threading.Thread(target=block) for _ in range(4)]
    for thread in threads:
        thread.start()
    inside.wait()  # all four hold it
    assert state == {"value": "ours", "applied": 1}
    release.set()
    for thread in threads:
        thread.join()
    assert state["value"] == "user's"
