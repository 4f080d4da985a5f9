"""The run-time encoders' matrix products: oneDNN's kernels where they are faster, torch's default elsewhere.

torch's default fp32 GEMM on x86 is oneMKL's, which picks its kernels by CPU vendor: on an AMD EPYC with
AVX-512 it runs its generic path (about 180 GFLOPS on two cores for a 175x384x1536 product), while oneDNN,
shipped in the same torch and dispatching on the instruction set, runs AVX-512 (about 440 GFLOPS). Both are
fp32; the sums are taken in another order, so results differ in the last bits (``benchmarks/
check_runtime_answers.py`` checks that every plan and CS of a trained model stays the same). A product of a
few rows (a one-command decoding step) is faster through MKL, so short inputs keep it.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

import torch
import torch.nn.functional as F

ONEDNN_MIN_ROWS = 5
"""Rows (tokens x batch) from which oneDNN's product is the faster one (measured: 25 rows 1.2-2x, 5 to 7 rows of a
decoding step 1.1-1.8x; 1 to 3 rows 0.4-1x)."""

_state = {"onednn": bool(torch.backends.mkldnn.is_available()) and hasattr(torch.ops.mkldnn, "_linear_pointwise")}  # type: ignore[no-untyped-call]


def linear(x: torch.Tensor, weight: torch.Tensor, bias: torch.Tensor | None) -> torch.Tensor:
    """``F.linear(x, weight, bias)``, through oneDNN for inputs of ``ONEDNN_MIN_ROWS`` rows or more.

    Inference only: oneDNN's product has no gradient, so with gradients on it is torch's default.
    """
    if _state["onednn"] and not torch.is_grad_enabled() and x.numel() >= ONEDNN_MIN_ROWS * x.shape[-1]:
        try:
            out: torch.Tensor = torch.ops.mkldnn._linear_pointwise(x, weight, bias, "none", [], "")
            return out
        except RuntimeError:
            # A build whose oneDNN lacks the kernel for this CPU or dtype: torch's default from now on.
            _state["onednn"] = False
    return F.linear(x, weight, bias)


@contextlib.contextmanager
def default_gemm() -> Iterator[None]:
    """torch's default product throughout the block: bit-for-bit what ``transformers``' layers compute."""
    before = _state["onednn"]
    _state["onednn"] = False
    try:
        yield
    finally:
        _state["onednn"] = before


__all__ = ["ONEDNN_MIN_ROWS", "default_gemm", "linear"]
