"""The run-time planner's matrix products: oneDNN's kernels where they are faster, torch's default elsewhere.

torch's default fp32 GEMM on x86 is oneMKL's, which picks its kernels by CPU vendor: on an AMD EPYC with
AVX-512 it runs its generic path (about 180 GFLOPS on two cores for a 175x384x1536 product), while oneDNN,
shipped in the same torch and dispatching on the instruction set, runs AVX-512 (about 440 GFLOPS). Both are
fp32; the sums are taken in another order, so results differ in the last bits (``benchmarks/
check_runtime_answers.py`` checks that every plan and CS of a trained model stays the same). A product of a
few rows (a one-command decoding step) is faster through MKL, so short inputs keep it.

oneDNN keeps a kernel, and memory with it, for every shape it has seen: each new row count cost about 0.6 MB,
so a session's prompts of every length grew the manager by hundreds of MB. Rows are therefore padded to a
bounded set of counts (multiples of 4 below 64, of 32 above), and the padding rows' results are dropped.

``MMF_ONEDNN=0`` in the environment keeps torch's default throughout (a CPU where MKL is the faster one).
"""

from __future__ import annotations

import contextlib
import contextvars
import os
from collections.abc import Callable, Iterator

import torch
import torch.nn.functional as F

ONEDNN_MIN_ROWS = 5
"""Rows (tokens x batch) from which oneDNN's product is the faster one (measured: 25 rows 1.2-2x, 5 to 7 rows of a
decoding step 1.1-1.8x; 1 to 3 rows 0.4-1x)."""

AVAILABLE = (
    os.environ.get("MMF_ONEDNN", "1") != "0"
    and bool(torch.backends.mkldnn.is_available())  # type: ignore[no-untyped-call]
    and hasattr(torch.ops.mkldnn, "_linear_pointwise")
)
"""Whether this torch has oneDNN's product (and the environment did not turn it off)."""

_onednn_product: Callable[..., torch.Tensor] | None = torch.ops.mkldnn._linear_pointwise if AVAILABLE else None
_reference = contextvars.ContextVar("reference_products", default=False)  # per thread and task
_refused: set[tuple[torch.dtype, str]] = set()  # inputs this build's oneDNN has no kernel for


def padded_rows(rows: int) -> int:
    """The row count a product of ``rows`` rows runs at: one of few counts, so oneDNN keeps few kernels."""
    step = 4 if rows < 64 else 32
    return -(-rows // step) * step


def linear(x: torch.Tensor, weight: torch.Tensor, bias: torch.Tensor | None) -> torch.Tensor:
    """``F.linear(x, weight, bias)``, through oneDNN for inputs of ``ONEDNN_MIN_ROWS`` rows or more.

    Inference only: oneDNN's product has no gradient, so with gradients on it is torch's default.
    """
    width = x.shape[-1]
    rows = x.numel() // width if width else 0
    kind = (x.dtype, x.device.type)
    if (
        _onednn_product is None
        or rows < ONEDNN_MIN_ROWS
        or torch.is_grad_enabled()
        or _reference.get()
        or kind in _refused
    ):
        return F.linear(x, weight, bias)
    flat = x.reshape(rows, width)
    padded = padded_rows(rows)
    if padded != rows:
        flat = F.pad(flat, (0, 0, 0, padded - rows))
    try:
        out = _onednn_product(flat, weight, bias, "none", [], "")
    except RuntimeError:
        _refused.add(kind)  # e.g. float64: torch's default for this kind from now on
        return F.linear(x, weight, bias)
    return out[:rows].reshape(*x.shape[:-1], weight.shape[0])


@contextlib.contextmanager
def default_gemm() -> Iterator[None]:
    """torch's default product in the block (this thread only): bit for bit what ``transformers``' layers compute."""
    token = _reference.set(True)
    try:
        yield
    finally:
        _reference.reset(token)


__all__ = ["AVAILABLE", "ONEDNN_MIN_ROWS", "default_gemm", "linear", "padded_rows"]
