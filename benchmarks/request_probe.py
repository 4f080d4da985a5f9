"""How well frozen MiniLM sentence embeddings alone name the request of unseen commands.

Fits a logistic regression (L2, LBFGS) from the mean-pooled, normalised all-MiniLM-L6-v2 embedding
of each training command to its request group (spec ``dataset.requests``), then prints the share
of the test commands it names right and the ones it misses. A high share says the request slot of
``minilm-seq2seq`` can carry the command alone (``hide_command_tokens``); a low one says keep the
command tokens visible (docs/training.md).

    .venv/bin/python benchmarks/request_probe.py [--vehicle rami_poc] [--plugins-dir examples]
"""

from __future__ import annotations

import argparse
import os
import platform
from pathlib import Path

import torch
from nearest_neighbour_baseline import embed  # benchmarks/ is on sys.path when run as a script
from transformers import AutoModel, AutoTokenizer

from mmframework.dataset import Record, build_dataset
from mmframework.planner.minilm_seq2seq import default_encoder_path
from mmframework.plugins import make_host
from mmframework.spec.models import VehicleSpec
from mmframework.training import to_train_examples


def scores(x: torch.Tensor, weights: torch.Tensor, bias: torch.Tensor) -> torch.Tensor:
    """The regression's class scores of normalised embeddings (cosine features scaled by 10)."""
    return x @ weights * 10 + bias


def fit_logistic_regression(x: torch.Tensor, y: torch.Tensor, classes: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Weights and bias of a multinomial logistic regression on cosine-scaled features."""
    weights = torch.zeros(x.shape[1], classes, requires_grad=True)
    bias = torch.zeros(classes, requires_grad=True)
    optimiser = torch.optim.LBFGS([weights, bias], max_iter=500)

    def closure() -> torch.Tensor:
        optimiser.zero_grad()
        loss = torch.nn.functional.cross_entropy(scores(x, weights, bias), y) + 1e-4 * (weights**2).sum()
        loss.backward()  # type: ignore[no-untyped-call]
        return loss

    optimiser.step(closure)  # type: ignore[no-untyped-call]
    return weights.detach(), bias.detach()


def command_requests(records: list[Record], spec: VehicleSpec) -> list[tuple[str, str]]:
    """The distinct (command, request group) pairs of the plain-plan records."""
    pairs = {
        (record.command, example.request)
        for record, example in zip(records, to_train_examples(records, spec), strict=True)
        if record.prompt_type == "classic" and example.request is not None
    }
    return sorted(pairs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vehicle", default="rami_poc")
    parser.add_argument("--plugins-dir", type=Path, default=None, help="folder of extra vehicle plugins")
    args = parser.parse_args()
    host = make_host(args.plugins_dir)
    spec = host.load_vehicle(args.vehicle)
    data = build_dataset(host.vehicle_for(spec))
    train = command_requests([*data.train, *data.val], spec)
    test = command_requests(list(data.test), spec)
    names = sorted({request for _, request in train})
    index = {name: i for i, name in enumerate(names)}
    folder = str(default_encoder_path())
    tokenizer = AutoTokenizer.from_pretrained(folder, local_files_only=True)
    model = AutoModel.from_pretrained(folder, local_files_only=True).eval()
    x = embed([c for c, _ in train], tokenizer, model)
    y = torch.tensor([index[r] for _, r in train])
    weights, bias = fit_logistic_regression(x, y, len(names))
    test_x = embed([c for c, _ in test], tokenizer, model)
    guesses = scores(test_x, weights, bias).argmax(dim=1).tolist()
    right = sum(names[g] == r for g, (_, r) in zip(guesses, test, strict=True))
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores")
    print(f"vehicle {args.vehicle}: {len(train)} training commands, {len(test)} test commands, {len(names)} requests")
    share = right / len(test)
    print(f"logistic regression on frozen embeddings, test requests named: {share:.3f} ({right}/{len(test)})")
    for g, (command, request) in zip(guesses, test, strict=True):
        if names[g] != request:
            print(f"  {request} <- {names[g]}: {command}")


if __name__ == "__main__":
    main()
