"""``hf-seq2seq``: LoRA fine-tuning of any local ``AutoModelForSeq2SeqLM`` (e.g. FLAN-T5).

Weights come from a local folder or the user's Hugging Face cache, never from the
network (``local_files_only=True``). Constrained decoding goes through
``prefix_allowed_tokens_fn`` with a trie over the tokenised tags. Imported lazily.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import torch
from peft import LoraConfig, PeftModel, TaskType, get_peft_model
from torch import nn
from transformers import AutoModelForSeq2SeqLM, AutoTokenizer, PreTrainedModel, PreTrainedTokenizerBase
from transformers.utils import logging as hf_logging

from mmframework.planner.backend import (
    OutputConstraint,
    ProgressCallback,
    TagSequence,
    TrainExample,
    TrainResult,
    TrainSettings,
)
from mmframework.planner.constraints import TokenTrie, TrieConstraint
from mmframework.planner.errors import ModelNotFoundError
from mmframework.planner.text_prep import encoder_text
from mmframework.planner.training_loop import Batch, eval_mode, mean_target_loss, run_training

NAME = "hf-seq2seq"
DEFAULT_BASE_MODEL = "google/flan-t5-base"
CONFIG_FILE = "planner.json"
MAX_INPUT_TOKENS = 512


def hf_cache_dir() -> Path:
    """The hub cache ``from_pretrained`` searches: ``HF_HUB_CACHE``, ``HF_HOME/hub`` or default."""
    if os.environ.get("HF_HUB_CACHE"):
        return Path(os.environ["HF_HUB_CACHE"]).expanduser()
    if os.environ.get("HF_HOME"):
        return Path(os.environ["HF_HOME"]).expanduser() / "hub"
    return Path("~/.cache/huggingface/hub").expanduser()


@contextlib.contextmanager
def _quiet_transformers() -> Iterator[None]:
    """Silence transformers' load reports and progress bars (we print nothing)."""
    level = hf_logging.get_verbosity()
    bars = not hf_logging.is_progress_bar_enabled()
    hf_logging.set_verbosity_error()  # type: ignore[no-untyped-call]
    hf_logging.disable_progress_bar()  # type: ignore[no-untyped-call]
    try:
        yield
    finally:
        hf_logging.set_verbosity(level)
        if not bars:
            hf_logging.enable_progress_bar()  # type: ignore[no-untyped-call]


def load_base(name: str) -> tuple[PreTrainedModel, PreTrainedTokenizerBase]:
    """Model and tokenizer from a local folder or the HF cache, offline.

    Raises:
        ModelNotFoundError: With every place searched, if either is missing.
    """
    local = Path(name).expanduser()
    cache = hf_cache_dir()
    source = str(local) if local.is_dir() else name
    try:
        with _quiet_transformers():
            tokenizer = AutoTokenizer.from_pretrained(source, local_files_only=True, cache_dir=cache)
            model = AutoModelForSeq2SeqLM.from_pretrained(source, local_files_only=True, cache_dir=cache)
    except (OSError, ValueError) as err:
        raise ModelNotFoundError(
            f"base model '{name}' not found offline: looked in local path {local.resolve()} "
            f"({'exists but unusable' if local.is_dir() else 'no such folder'}) and in the "
            f"Hugging Face cache {cache} (from HF_HUB_CACHE, HF_HOME or "
            "~/.cache/huggingface/hub); copy the model there or give its local folder"
            f" [{type(err).__name__}]"
        ) from None
    return model, tokenizer


class _Tokens:
    """Tag/answer tokenisation consistent between training labels and the tries."""

    def __init__(self, tokenizer: PreTrainedTokenizerBase, tags: Sequence[str]) -> None:
        self.tokenizer = tokenizer
        eos = tokenizer.eos_token_id
        if eos is None:
            raise ValueError("the tokenizer has no EOS token")
        self.eos_id: int = int(eos)
        self._ids: dict[str, list[int]] = {}
        self.separator = self._separator(tags)
        self._tries: dict[OutputConstraint, TrieConstraint] = {}

    def ids(self, text: str) -> list[int]:
        if text not in self._ids:
            self._ids[text] = list(self.tokenizer(text, add_special_tokens=False)["input_ids"])
        return self._ids[text]

    def _separator(self, tags: Sequence[str]) -> list[int]:
        sample = tags[0] if tags else "a"
        one, two = self.ids(sample), self.ids(f"{sample}, {sample}")
        middle = two[len(one) : len(two) - len(one)]
        if two[: len(one)] == one and two[len(two) - len(one) :] == one and middle:
            return middle
        return self.ids(",")

    def label_ids(self, target: str, tags: Sequence[str]) -> list[int]:
        """Label ids; plans of declared tags use exactly the trie's tokenisation."""
        parts = target.split(", ")  # a training target as the dataset writes it (``Plan.text``), not a model's answer
        if tags and all(p in tags for p in parts):
            ids: list[int] = []
            for i, part in enumerate(parts):
                ids += (self.separator if i else []) + self.ids(part)
            return [*ids, self.eos_id]
        ids = self.ids(target)
        return [*ids, self.eos_id]

    def constraint(self, spec: OutputConstraint) -> TrieConstraint:
        if spec not in self._tries:
            trie = TokenTrie()
            for entry in spec.tags if isinstance(spec, TagSequence) else spec.options:
                if self.ids(entry):
                    trie.add(self.ids(entry), entry)
            self._tries[spec] = TrieConstraint.for_spec(trie, self.eos_id, self.separator, spec)
        return self._tries[spec]


def _walk(trie: TrieConstraint, ids: Sequence[int]) -> Any:
    state = trie.start()
    for token in ids:
        if state.done:
            break
        try:
            trie.advance(state, token)
        except ValueError:
            state.done = True
    return state


class HfPlanner:
    """A loaded ``hf-seq2seq`` planner (implements ``PlannerModel``)."""

    def __init__(self, model: nn.Module, tokenizer: PreTrainedTokenizerBase, config: dict[str, Any]) -> None:
        self.model = model
        self.tokenizer = tokenizer
        self.config = config
        self.tokens = _Tokens(tokenizer, config["output_tags"])
        self.drop_lines = frozenset(config.get("drop_lines", ()))

    def _device(self) -> torch.device:
        return next(self.model.parameters()).device

    def tokenize(self, prompts: Sequence[str]) -> dict[str, torch.Tensor]:
        """Encoder inputs, dynamic padding, operations line dropped."""
        texts = [encoder_text(p, self.drop_lines) for p in prompts]
        enc = self.tokenizer(texts, padding=True, truncation=True, max_length=MAX_INPUT_TOKENS, return_tensors="pt")
        return {k: enc[k].to(self._device()) for k in ("input_ids", "attention_mask")}

    @torch.no_grad()
    def generate(
        self,
        prompts: Sequence[str],
        *,
        constraint: OutputConstraint | None,
        temperature: float = 0.0,
        seed: int | None = None,
    ) -> list[str]:
        """Plan or answer every prompt in one batch; see ``PlannerModel.generate``."""
        if not prompts:
            return []
        trie = self.tokens.constraint(constraint) if constraint is not None else None
        kwargs: dict[str, Any] = {"max_new_tokens": int(self.config["max_new_tokens"]), "num_beams": 1}
        if temperature > 0:
            kwargs.update(do_sample=True, temperature=temperature, top_k=0, top_p=1.0)
        else:
            kwargs.update(do_sample=False)
        if trie is not None:
            eos = self.tokens.eos_id

            def allowed(batch_id: int, ids: torch.Tensor) -> list[int]:
                state = _walk(trie, ids.tolist()[1:])  # [1:] drops the decoder start token
                return [eos] if state.done else trie.allowed(state)

            kwargs["prefix_allowed_tokens_fn"] = allowed
        with eval_mode(self.model), torch.random.fork_rng(devices=[]):
            if seed is not None:
                torch.manual_seed(seed)
            generate: Any = self.model.generate  # PeftModel forwards to the base model
            out = generate(**self.tokenize(prompts), **kwargs)
        rows = [row[1:] for row in out.tolist()]
        if trie is not None:
            return [trie.text(_walk(trie, row)) for row in rows]
        texts = self.tokenizer.batch_decode(rows, skip_special_tokens=True, clean_up_tokenization_spaces=True)
        return [re.sub(r"\s+,", ",", " ".join(t.split())) for t in texts]

    def labels(self, targets: Sequence[str]) -> torch.Tensor:
        """Label ids of ``targets``, padded with -100 (ignored by the loss)."""
        tags = self.config["output_tags"]
        ids = [self.tokens.label_ids(target, tags) for target in targets]
        padded = torch.full((len(ids), max(len(row) for row in ids)), -100, dtype=torch.long)
        for i, row in enumerate(ids):
            padded[i, : len(row)] = torch.tensor(row)
        return padded

    @torch.no_grad()
    def score(self, prompts: Sequence[str], targets: Sequence[str]) -> list[float]:
        """Teacher-forced cross-entropy of each target, averaged over its tokens (the report's loss)."""
        if not prompts:
            return []
        with eval_mode(self.model):
            labels = self.labels(targets).to(self._device())
            logits = self.model(**self.tokenize(prompts), labels=labels).logits
        return mean_target_loss(logits, labels)

    def save(self, directory: Path) -> None:
        """Write the LoRA adapter (safetensors), tokenizer and ``planner.json``."""
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        peft_model = self.model
        assert isinstance(peft_model, PeftModel)
        # save_embedding_layers=False: otherwise peft looks the base model up on the hub
        peft_model.save_pretrained(str(directory / "adapter"), safe_serialization=True, save_embedding_layers=False)
        self.tokenizer.save_pretrained(str(directory / "tokenizer"))
        (directory / CONFIG_FILE).write_text(json.dumps(self.config, indent=2))


class _LossModule(nn.Module):
    """Makes ``forward`` return the loss tensor the shared loop expects."""

    def __init__(self, model: nn.Module) -> None:
        super().__init__()
        self.model = model

    def forward(self, **batch: torch.Tensor) -> torch.Tensor:
        loss: torch.Tensor = self.model(**batch).loss
        return loss


class _HfJob:
    def __init__(self, planner: HfPlanner) -> None:
        self._planner = planner
        self.module: nn.Module = _LossModule(planner.model)

    def collate(self, examples: Sequence[TrainExample], *, cached: bool) -> Batch:
        batch = {k: v.cpu() for k, v in self._planner.tokenize([ex.prompt for ex in examples]).items()}
        batch["labels"] = self._planner.labels([ex.target for ex in examples])
        return batch

    def cache_encoder(self, examples: Sequence[TrainExample]) -> bool:
        return False  # every epoch fine-tunes the whole LoRA model

    def planner(self, *, cached: bool = False) -> HfPlanner:
        return self._planner

    def save(self, directory: Path) -> None:
        self._planner.save(directory)


class HfSeq2SeqBackend:
    """LoRA fine-tuning of a local seq2seq model (implements ``ModelBackend``)."""

    name = NAME

    def train(
        self,
        train: Sequence[TrainExample],
        val: Sequence[TrainExample],
        settings: TrainSettings,
        out_dir: Path,
        progress: ProgressCallback | None = None,
        resume: bool = False,
    ) -> TrainResult:
        """Fine-tune; see ``ModelBackend.train``.

        Raises:
            ModelNotFoundError: If the base model is not available offline.
        """
        from mmframework.planner.text_prep import droppable_lines

        base = settings.base_model or DEFAULT_BASE_MODEL
        model, tokenizer = load_base(base)
        torch.manual_seed(settings.seed)
        lora = LoraConfig(
            task_type=TaskType.SEQ_2_SEQ_LM,
            r=settings.lora_r,
            lora_alpha=settings.lora_alpha,
            lora_dropout=settings.lora_dropout,
            target_modules=list(settings.target_modules) if settings.target_modules else "all-linear",
        )
        peft_model = get_peft_model(model, lora)
        config = {
            "backend": NAME,
            "format_version": 1,
            "base_model": base,
            "output_tags": list(settings.output_tags),
            "answer_options": list(settings.answer_options),
            "max_new_tokens": settings.max_new_tokens,
            "constrained_decoding": settings.constrained_decoding,
            "drop_lines": sorted(droppable_lines(train)),
        }
        planner = HfPlanner(peft_model, tokenizer, config)
        return run_training(_HfJob(planner), train, val, settings, out_dir, progress, resume)

    def load(self, directory: Path) -> HfPlanner:
        """Load a saved adapter onto its offline base model.

        Raises:
            ModelNotFoundError: If the folder or the base model is missing.
        """
        directory = Path(directory)
        path = directory / CONFIG_FILE
        if not path.is_file():
            raise ModelNotFoundError(f"no {NAME} model in {directory}: {path} is missing")
        config = json.loads(path.read_text())
        model, _ = load_base(config["base_model"])
        with _quiet_transformers():
            tokenizer = AutoTokenizer.from_pretrained(str(directory / "tokenizer"), local_files_only=True)
        peft_model = PeftModel.from_pretrained(model, str(directory / "adapter"))
        peft_model.eval()
        return HfPlanner(peft_model, tokenizer, config)
