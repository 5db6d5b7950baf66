"""A random stream that gives the same numbers on every machine, forever.

Variants must be reproducible from (exam or template id, seed) on any machine and
any version of Python or numpy, so sampling does not use either library's generator:
the stream is SHA-256 in counter mode over a key, and integers are drawn by
rejection (no modulo bias).
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from typing import TypeVar

T = TypeVar("T")


class Stream:
    """Deterministic random numbers from a key (bytes or text).

    >>> s = Stream("example")
    >>> [s.integer(1, 6) for _ in range(5)]
    [4, 1, 6, 6, 1]
    >>> Stream("example").integer(1, 6) == Stream("example").integer(1, 6)
    True
    """

    def __init__(self, key: bytes | str):
        self._key = key.encode() if isinstance(key, str) else bytes(key)
        self._counter = 0
        self._buffer = b""

    def _bytes(self, n: int) -> bytes:
        while len(self._buffer) < n:
            block = hashlib.sha256(self._key + b"\x00" + self._counter.to_bytes(8, "big")).digest()
            self._counter += 1
            self._buffer += block
        out, self._buffer = self._buffer[:n], self._buffer[n:]
        return out

    def bits(self, k: int) -> int:
        """A uniform integer in ``[0, 2^k)``."""
        raw = int.from_bytes(self._bytes((k + 7) // 8), "big")
        return raw >> ((8 - k % 8) % 8)

    def integer(self, low: int, high: int) -> int:
        """A uniform integer in ``[low, high]`` (both included)."""
        if high < low:
            raise ValueError(f"Expected low <= high, got {low} > {high}")
        span = high - low + 1
        k = max(1, (span - 1).bit_length())
        while True:
            x = self.bits(k)
            if x < span:
                return low + x

    def uniform(self) -> float:
        """A uniform float in ``[0, 1)`` with 53 random bits."""
        return self.bits(53) / (1 << 53)

    def choice(self, items: Sequence[T]) -> T:
        """One element of ``items``, uniformly."""
        if not items:
            raise ValueError("Expected a non-empty sequence to choose from")
        return items[self.integer(0, len(items) - 1)]
