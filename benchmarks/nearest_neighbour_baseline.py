"""Baseline without fine-tuning: the nearest training prompt by frozen MiniLM embedding gives the plan.

Embeds the whole prompt (mean pooling over all-MiniLM-L6-v2, the same encoder the embedded default starts
from, no hand-written rules), predicts the target of the most similar training prompt (cosine), and prints
test-set sequence accuracy overall and split by context dependence, so the value of fine-tuning shows
beside `mmf evaluate`.

    .venv/bin/python benchmarks/nearest_neighbour_baseline.py [--vehicle rami_poc]
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from typing import Any

import torch
from transformers import AutoModel, AutoTokenizer

from mmframework.dataset import build_dataset
from mmframework.planner.minilm_seq2seq import default_encoder_path
from mmframework.plugins import make_host


def embed(texts: list[str], tokenizer: Any, model: Any, batch: int = 32) -> torch.Tensor:
    """Mean-pooled, L2-normalised sentence embeddings."""
    out = []
    with torch.inference_mode():
        for i in range(0, len(texts), batch):
            enc = tokenizer(texts[i : i + batch], padding=True, truncation=True, max_length=256, return_tensors="pt")
            hidden = model(**enc).last_hidden_state
            mask = enc["attention_mask"].unsqueeze(-1).float()
            pooled = (hidden * mask).sum(1) / mask.sum(1)
            out.append(torch.nn.functional.normalize(pooled, dim=-1))
    return torch.cat(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vehicle", default="rami_poc")
    args = parser.parse_args()
    host = make_host()
    spec = host.load_vehicle(args.vehicle)
    data = build_dataset(host.vehicle_for(spec))
    train = [r for r in (*data.train, *data.val) if r.prompt_type != "self_reflection"]
    test = list(data.test)
    folder = str(default_encoder_path())
    tokenizer = AutoTokenizer.from_pretrained(folder, local_files_only=True)
    model = AutoModel.from_pretrained(folder, local_files_only=True).eval()
    started = time.perf_counter()
    train_vectors = embed([r.prompt for r in train], tokenizer, model)
    fit_seconds = time.perf_counter() - started
    started = time.perf_counter()
    test_vectors = embed([r.prompt for r in test], tokenizer, model)
    nearest = (test_vectors @ train_vectors.T).argmax(dim=1).tolist()
    answer_ms = (time.perf_counter() - started) / len(test) * 1000
    correct = [train[j].target == r.target for r, j in zip(test, nearest, strict=True)]
    context = [c for c, r in zip(correct, test, strict=True) if r.context_dependent]
    free = [c for c, r in zip(correct, test, strict=True) if not r.context_dependent]
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}"
    )
    print(f"vehicle {args.vehicle}: {len(train)} training prompts, {len(test)} test prompts")
    print(f"nearest-neighbour test accuracy: {sum(correct) / len(correct):.3f} ({sum(correct)}/{len(correct)})")
    print(f"  context-dependent: {sum(context) / max(len(context), 1):.3f} ({sum(context)}/{len(context)})")
    print(f"  context-free:      {sum(free) / max(len(free), 1):.3f} ({sum(free)}/{len(free)})")
    print(f"embedding the training prompts: {fit_seconds:.1f} s; per test prompt: {answer_ms:.1f} ms")


if __name__ == "__main__":
    main()
