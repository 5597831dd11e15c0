"""Peak memory of one call, as the kernel counts it (every allocator: numpy, scipy's C++, Eigen in libigl).

Linux only: free heap pages are handed back (``malloc_trim``), the peak resident set size is reset (writing 5 to
``/proc/self/clear_refs``), the call runs, and the peak (``VmHWM``) less the resident size before is what the call
added — its temporaries and its result. Elsewhere the measurement is unavailable (``None``).
"""

from __future__ import annotations

import ctypes
import gc
from pathlib import Path
from typing import Any, Callable

_STATUS = Path("/proc/self/status")
_CLEAR_REFS = Path("/proc/self/clear_refs")


def _kilobytes(field: str) -> int:
    for line in _STATUS.read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1])
    raise OSError(f"{field} not in {_STATUS}")


def peak_bytes(run: Callable[..., Any], *args) -> int | None:
    """Bytes of resident memory that ``run(*args)`` adds at its peak, or ``None`` where the kernel can't say."""
    try:
        libc = ctypes.CDLL("libc.so.6")
        gc.collect()
        libc.malloc_trim(0)
        _CLEAR_REFS.write_text("5")
        before = _kilobytes("VmRSS")
    except OSError:
        return None
    result = run(*args)
    peak = _kilobytes("VmHWM")
    del result
    return max(peak - before, 0) * 1024
