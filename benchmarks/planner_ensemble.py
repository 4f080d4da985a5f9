"""Validation and test accuracy of an ensemble of trained embedded-default planners of one vehicle.

Each decoding step takes the mean of the members' next-token log-probabilities; the decoding loop,
its constraint and the metrics are the library's own (``MiniLMPlanner.generate``, training's
``count_generated``, ``evaluate_items``).
Run alone (other torch processes on the 2 cores distort the timings only):

    .venv/bin/python benchmarks/planner_ensemble.py zeno_ros DIR [DIR ...]

The DIRs are model folders of the vehicle trained on the same dataset (e.g. the committed spec with
``--seed 14`` beside the committed model); one DIR gives that model's own figures. Prints validation
sequence accuracy (all examples and plans only), test sequence accuracy and the test errors.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import torch
from torch import nn

if TYPE_CHECKING:
    from mmframework.planner.minilm_seq2seq import MiniLMPlanner


class EnsembleNet(nn.Module):
    """Members' networks behind the one-network interface ``MiniLMPlanner`` generates with."""

    def __init__(self, nets: Sequence[nn.Module]) -> None:
        super().__init__()
        self.members: Any = nn.ModuleList(nets)
        first: Any = nets[0]
        self.embed = first.embed
        self.max_len = first.max_len

    def memory_kv(self, memories: list[torch.Tensor]) -> list[Any]:
        return [net.memory_kv(memory) for net, memory in zip(self.members, memories, strict=True)]

    def step(
        self, token: torch.Tensor, position: int, memory_kv: list[Any], memory_mask: torch.Tensor, cache: Any
    ) -> tuple[torch.Tensor, list[Any]]:
        caches = cache if cache is not None else [None] * len(self.members)
        logits: list[torch.Tensor] = []
        new: list[Any] = []
        for net, kv, member_cache in zip(self.members, memory_kv, caches, strict=True):
            member_logits, member_new = net.step(token, position, kv, memory_mask, member_cache)
            logits.append(member_logits)
            new.append(member_new)
        return mean_probabilities(logits), new

    def decode(self, memories: list[torch.Tensor], mask: torch.Tensor, decoder_input_ids: torch.Tensor) -> torch.Tensor:
        """Teacher-forced log-probabilities (``MiniLMPlanner.score`` reads them as logits)."""
        members = zip(self.members, memories, strict=True)
        return mean_probabilities([net.decode(memory, mask, decoder_input_ids) for net, memory in members])


def mean_probabilities(logits: list[torch.Tensor]) -> torch.Tensor:
    """Log of the mean of the members' next-token probabilities."""
    logps = torch.stack([torch.log_softmax(x, dim=-1) for x in logits])
    return torch.logsumexp(logps, dim=0) - math.log(len(logits))


def ensemble(planners: Sequence[MiniLMPlanner]) -> MiniLMPlanner:
    """One planner that decodes with the mean of the members' token probabilities."""
    from mmframework.planner.minilm_seq2seq import MiniLMPlanner

    first = planners[0]
    for other in planners[1:]:
        if other.vocab.tokens != first.vocab.tokens:
            raise SystemExit("the models have different output vocabularies (other datasets?)")
    net: Any = EnsembleNet([p.net for p in planners])
    combined = MiniLMPlanner(net, first.tokenizer, first.vocab, first.config)

    def encode(prompts: Sequence[str]) -> tuple[list[torch.Tensor], torch.Tensor]:
        encoded = [p.encode(prompts) for p in planners]
        return [memory for memory, _ in encoded], encoded[0][1]  # one tokenizer: the same mask

    combined.encode_prompts = encode  # type: ignore[assignment]
    return combined


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vehicle")
    parser.add_argument("models", nargs="+", type=Path)
    args = parser.parse_args()
    torch.set_num_threads(2)

    from mmframework.cli.app import host
    from mmframework.dataset import build_dataset
    from mmframework.evaluation import evaluate_items, test_items
    from mmframework.planner.training_loop import GenerationCounts, count_generated
    from mmframework.training import load_planner, to_train_examples, train_settings

    plugins = host()
    spec = plugins.load_vehicle(args.vehicle)
    members: list[Any] = [load_planner(spec, plugins, adapter=folder) for folder in args.models]
    planner = ensemble(members)
    settings = train_settings(spec, plugins)
    val = to_train_examples(build_dataset(spec, host=plugins).val, spec)
    counts = GenerationCounts()
    for start in range(0, len(val), 32):  # the batches of training's validation
        counts = count_generated(planner, val[start : start + 32], settings, counts)
    items, _ = test_items(spec, plugins)
    results = evaluate_items(spec, planner, items, host=plugins, confidence=False, unconstrained=False)
    errors = [f"  {r.command!r}: {r.target} -> {r.predicted}" for r in results if r.predicted != r.target]
    print(f"models: {', '.join(str(m) for m in args.models)}")
    print(f"validation sequence accuracy {counts.exact / len(val):.4f} (plans {counts.plans_exact / counts.plans:.4f})")
    print(f"test sequence accuracy {1 - len(errors) / len(items):.4f} ({len(items) - len(errors)}/{len(items)})")
    print("\n".join(errors))


if __name__ == "__main__":
    main()
