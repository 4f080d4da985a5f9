"""Novelty of a request: how far its command lies from every command the vehicle was trained on.

The signal is the cosine similarity of the command's sentence embedding to its nearest training
command (1.0: a training phrasing; near 0: unrelated). The embedding is the packaged
all-MiniLM-L6-v2, a sentence-embedding model, mean-pooled and L2-normalised, whatever the planner's
backend: its own fine-tuned encoder reads prompts, not bare commands, and a shared embedding keeps
the signal comparable between backends.

The training commands' embeddings are stored in the model folder (``novelty.npz``) when the model is
trained; a folder without the file (a model trained before it existed) gets it computed from its
dataset on first use and cached there. Torch is imported only inside the functions that embed and compare.
"""

from __future__ import annotations

import contextlib
import io
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
import numpy.typing as npt

from mmframework.confidence.paraphrase import normalise_command
from mmframework.errors import MmfError
from mmframework.fileio import write_bytes_atomic

if TYPE_CHECKING:
    import torch

Progress = Callable[[str, int, int], None]
"""``(stage, done, total)`` after each batch of embeddings (``evaluation.runner.Progress``)."""

NOVELTY_FILE = "novelty.npz"
MAPPED_FILE = "novelty.f16.npy"
"""The vectors of ``novelty.npz`` uncompressed beside it, which a manager memory-maps instead of inflating."""
ENCODER_NAME = "all-MiniLM-L6-v2 (packaged), mean pooling"
_EMBED_BATCH = 64


@lru_cache(maxsize=1)
def _sentence_encoder() -> tuple[Any, Any]:
    """The packaged MiniLM and its tokenizer, loaded once per process (no transformers import).

    Its weights are memory-mapped and shared with the planner's encoder, whose lower layers they are.
    """
    from mmframework.planner.fast_tokenizer import FastTokenizer
    from mmframework.planner.minilm_planner import base_encoder, default_encoder_path

    folder = default_encoder_path()
    return FastTokenizer(folder), base_encoder(folder)


def embed_commands(commands: Sequence[str], *, progress: Progress | None = None) -> npt.NDArray[np.float32]:
    """Mean-pooled, L2-normalised sentence embeddings of ``commands``, shape ``(n, 384)``.

    Args:
        commands: The commands, embedded as given (``NoveltyIndex.similarity`` removes repeats first).
        progress: Called as ``progress("embedding", done, total)`` after each batch.
    """
    import torch

    tokenizer, model = _sentence_encoder()
    out: list[npt.NDArray[np.float32]] = []
    with torch.inference_mode():
        for start in range(0, len(commands), _EMBED_BATCH):
            if progress is not None and start == 0:
                progress("embedding", 0, len(commands))  # the bar shows before the first batch is done
            batch = [normalise_command(c) for c in commands[start : start + _EMBED_BATCH]]
            enc = tokenizer(batch, padding=True, truncation=True, max_length=128, return_tensors="pt")
            hidden = model(enc["input_ids"], enc["attention_mask"])
            mask = enc["attention_mask"].unsqueeze(-1).to(hidden.dtype)
            pooled = (hidden * mask).sum(1) / mask.sum(1).clamp(min=1.0)
            out.append(torch.nn.functional.normalize(pooled, dim=-1).numpy().astype(np.float32))
            if progress is not None:
                progress("embedding", min(len(commands), start + _EMBED_BATCH), len(commands))
    if not out:
        return np.zeros((0, 384), dtype=np.float32)
    return np.concatenate(out)


class CommandRecord(Protocol):
    """What the index reads of a dataset record (``dataset.Record`` has it): its command and prompt type."""

    @property
    def command(self) -> str: ...

    @property
    def prompt_type(self) -> str: ...


def training_commands(records: Iterable[CommandRecord]) -> list[str]:
    """The distinct commands of the plan records (self-reflection records repeat their plan's command)."""
    seen = dict.fromkeys(
        normalise_command(r.command).lower() for r in records if r.prompt_type != "self_reflection" and r.command
    )
    return [c for c in seen if c]


@dataclass(frozen=True)
class NoveltyIndex:
    """The training commands' embeddings, and the nearest-neighbour similarity of new commands to them.

    ``vectors`` are float32 when just embedded, the stored float16 values when loaded (memory-mapped).
    """

    vectors: npt.NDArray[np.float32] | npt.NDArray[np.float16]

    @classmethod
    def build(cls, commands: Sequence[str]) -> NoveltyIndex:
        """Embed ``commands`` (the training commands)."""
        return cls(embed_commands(commands))

    def similarity(self, commands: Sequence[str], *, progress: Progress | None = None) -> list[float]:
        """Cosine similarity of each command to its nearest training command (0.0 with no training command).

        Commands that normalise alike are embedded once: a test file that repeats a command costs one embedding.

        Args:
            commands: The commands.
            progress: Called as ``progress("embedding", done, total)`` over the distinct commands.
        """
        if not commands:
            return []
        if len(self.vectors) == 0:
            return [0.0] * len(commands)
        keys = [normalise_command(c) for c in commands]
        distinct = list(dict.fromkeys(keys))
        import torch

        queries = torch.from_numpy(embed_commands(distinct, progress=progress))
        # torch's product, not numpy's: OpenBLAS's spinning workers take a core from torch's (cli.keep_cores_for_torch).
        nearest = (queries @ self._widened_transpose).amax(dim=1).tolist()
        by_key = {key: min(1.0, max(-1.0, s)) for key, s in zip(distinct, nearest, strict=True)}
        return [by_key[key] for key in keys]

    @cached_property
    def _widened_transpose(self) -> torch.Tensor:
        # Widened once, not at every command: a few MB kept instead of milliseconds spent per request.
        import torch

        return torch.from_numpy(self.vectors.T.astype(np.float32))

    def save(self, directory: Path) -> Path:
        """Write ``novelty.npz`` (float16: a few hundred kB for thousands of commands) atomically."""
        buffer = io.BytesIO()
        np.savez_compressed(buffer, vectors=self.vectors.astype(np.float16), encoder=np.array(ENCODER_NAME))
        path = directory / NOVELTY_FILE
        write_bytes_atomic(path, buffer.getvalue())
        return path

    @classmethod
    def load(cls, directory: Path) -> NoveltyIndex | None:
        """The stored index of a model folder, or None when absent or unreadable (then it is rebuilt).

        The vectors are memory-mapped from ``novelty.f16.npy`` when it is as new as ``novelty.npz``; otherwise
        they are read from the archive and that file is written for the next start (where the folder allows).
        Either way they are the archive's float16 values, widened to float32 where a query needs them.
        """
        path = directory / NOVELTY_FILE
        try:
            with np.load(path) as data:
                if str(data["encoder"]) != ENCODER_NAME:
                    return None
                mapped = _mapped_vectors(directory, path)
                if mapped is not None:
                    return cls(mapped)
                vectors = data["vectors"]
        except (OSError, KeyError, ValueError):
            return None
        # A read-only model folder (write_bytes_atomic reports it as MmfError): read the archive again next time.
        with contextlib.suppress(OSError, MmfError):
            buffer = io.BytesIO()
            np.save(buffer, vectors.astype(np.float16))
            write_bytes_atomic(directory / MAPPED_FILE, buffer.getvalue())
        return cls(vectors)


def _mapped_vectors(directory: Path, archive: Path) -> npt.NDArray[np.float16] | None:
    """The memory-mapped ``novelty.f16.npy`` of a folder, or None when missing, older than ``archive`` or broken."""
    mapped = directory / MAPPED_FILE
    try:
        if mapped.stat().st_mtime < archive.stat().st_mtime:
            return None  # the index was rebuilt since
        vectors: npt.NDArray[np.float16] = np.load(mapped, mmap_mode="r")
    except (OSError, ValueError):
        return None
    return vectors if vectors.dtype == np.float16 and vectors.ndim == 2 else None


def stored_novelty_index(directory: Path, vehicle: str) -> NoveltyIndex:
    """The novelty index stored in a model folder, for the online side, which never rebuilds a dataset.

    Raises:
        MmfError: The folder has none (a model trained before novelty existed): ``mmf train`` adds it.
    """
    found = NoveltyIndex.load(directory)
    if found is None:
        msg = f"{directory} has no novelty index ({NOVELTY_FILE}): run `mmf train {vehicle}` to add it"
        raise MmfError(msg)
    return found


def write_novelty_index(directory: Path, records: Iterable[CommandRecord]) -> Path:
    """Embed the training commands of ``records`` and store them in the model folder (at training time)."""
    return NoveltyIndex.build(training_commands(records)).save(directory)


def novelty_index_for(directory: Path, training_records: Callable[[], Iterable[CommandRecord]]) -> NoveltyIndex:
    """The novelty index stored in a model folder, else built from ``training_records()`` and cached there.

    Args:
        directory: The model folder.
        training_records: Rebuilds the training split the model was trained on (called only when the
            folder has no index: a model trained before novelty existed).
    """
    found = NoveltyIndex.load(directory)
    if found is not None:
        return found
    index = NoveltyIndex.build(training_commands(training_records()))
    with contextlib.suppress(OSError):  # a read-only model folder: use the index, rebuild it next time
        index.save(directory)
    return index


__all__ = [
    "NOVELTY_FILE",
    "NoveltyIndex",
    "embed_commands",
    "novelty_index_for",
    "stored_novelty_index",
    "training_commands",
    "write_novelty_index",
]
