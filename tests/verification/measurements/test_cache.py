"""The per-process cache of the measurements package: cached() and clear_cache()."""

from verification.measurements import cached, clear_cache


def test_clear_cache_empties_every_cache_made_with_cached():
    calls = []

    @cached
    def square(x):
        """Square x (and count the call)."""
        calls.append(x)
        return x * x

    @cached
    def cube(x):
        calls.append(-x)
        return x**3

    assert (square(3), square(3), cube(2), cube(2)) == (9, 9, 8, 8)
    assert calls == [3, -2]                     # each computed once
    assert square.__doc__ == "Square x (and count the call)."
    clear_cache()
    assert (square(3), cube(2)) == (9, 8)
    assert calls == [3, -2, 3, -2]              # computed again after clear_cache()
