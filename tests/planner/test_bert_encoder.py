"""The run-time BERT encoder and tokenizer against transformers', on the packaged MiniLM: the same numbers."""

from __future__ import annotations

from pathlib import Path

import pytest

torch = pytest.importorskip("torch")
transformers = pytest.importorskip("transformers")

from mmframework.planner import gemm  # noqa: E402
from mmframework.planner.bert_encoder import BertShape, merge_lora  # noqa: E402
from mmframework.planner.fast_tokenizer import FastTokenizer  # noqa: E402
from mmframework.planner.gemm import ONEDNN_MIN_ROWS, default_gemm, linear, padded_rows  # noqa: E402
from mmframework.planner.minilm_planner import base_encoder, default_encoder_path  # noqa: E402
from mmframework.planner.minilm_seq2seq import load_encoder  # noqa: E402
from mmframework.testing.components import missing_component  # noqa: E402

TEXTS = [
    "surface now",
    "Current knowledge: 2 yellow buoys found, the gate is ahead\nCommand: go through the gate, then surface",
    "",
    "Ünïcödé  spaces\tand\u00a0odd   ─ characters, 3.5 m",
    "word " * 300,  # past the longest input: truncated
]


@pytest.fixture(scope="module")
def folder() -> Path:
    return default_encoder_path()


@pytest.mark.parametrize("max_length", [128, 256])
def test_the_fast_tokenizer_returns_what_transformers_returns(folder: Path, max_length: int) -> None:
    reference = transformers.AutoTokenizer.from_pretrained(str(folder), local_files_only=True)
    fast = FastTokenizer(folder)
    for batch in (TEXTS, TEXTS[:1], TEXTS[1:3]):
        call = {"padding": True, "truncation": True, "max_length": max_length, "return_tensors": "pt"}
        expected = reference(batch, return_offsets_mapping=True, **call)
        got = fast(batch, return_offsets_mapping=True, **call)
        for key in ("input_ids", "token_type_ids", "attention_mask", "offset_mapping"):
            assert torch.equal(got[key], expected[key]), key
        assert fast.decode(got["input_ids"][0]) == reference.decode(expected["input_ids"][0])
    with pytest.raises(ValueError, match="pads, truncates"):
        fast(TEXTS, padding=False, truncation=True, max_length=8, return_tensors="pt")


def test_the_encoder_gives_transformers_hidden_states_bit_for_bit(folder: Path) -> None:
    reference = load_encoder(folder).eval()
    encoder = base_encoder(folder)
    tokenizer = FastTokenizer(folder)
    for batch in (TEXTS, TEXTS[:1], [TEXTS[1], TEXTS[1]]):  # padded, unpadded
        enc = tokenizer(batch, padding=True, truncation=True, max_length=128, return_tensors="pt")
        with torch.inference_mode(), default_gemm():
            expected = reference(**enc).last_hidden_state
            got = encoder(enc["input_ids"], enc["attention_mask"])
            assert torch.equal(got, expected)
            additive = (1.0 - enc["attention_mask"][:, None, None, :].float()) * torch.finfo(torch.float32).min
            h_ref, h = reference.embeddings(input_ids=enc["input_ids"]), encoder.embeddings(enc["input_ids"])
            for layer_ref, layer in zip(reference.encoder.layer, encoder.encoder.layer, strict=True):
                h_ref, h = layer_ref(h_ref, attention_mask=additive), layer(h, attention_mask=additive)
                assert torch.equal(h, h_ref)


def test_with_onednn_products_the_hidden_states_agree_to_fp32_rounding(folder: Path) -> None:
    reference = load_encoder(folder).eval()
    encoder = base_encoder(folder)
    enc = FastTokenizer(folder)(TEXTS, padding=True, truncation=True, max_length=128, return_tensors="pt")
    with torch.inference_mode():
        expected = reference(**enc).last_hidden_state
        got = encoder(enc["input_ids"], enc["attention_mask"])
    torch.testing.assert_close(got, expected, rtol=1e-4, atol=1e-4)


def _counting(monkeypatch: pytest.MonkeyPatch) -> list[tuple[int, ...]]:
    """The input shapes of every oneDNN product from now on (skips where this torch has none)."""
    if gemm._onednn_product is None:
        missing_component(
            "this torch has no oneDNN product, or MMF_ONEDNN=0 is set", install="the torch==2.13.0 CPU wheel has it"
        )
    product, shapes = gemm._onednn_product, []

    def count(x: torch.Tensor, *args: object) -> torch.Tensor:
        shapes.append(tuple(x.shape))
        return product(x, *args)

    monkeypatch.setattr(gemm, "_onednn_product", count)
    return shapes


def test_the_onednn_product_is_the_linear_map(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(gemm, "_refused", set())  # the float64 case below is remembered: forgotten after
    shapes = _counting(monkeypatch)
    generator = torch.Generator().manual_seed(0)
    weight, bias = torch.randn(96, 384, generator=generator), torch.randn(96, generator=generator)
    for size in ((1, 384), (ONEDNN_MIN_ROWS - 1, 384), (ONEDNN_MIN_ROWS, 384), (175, 384), (3, 37, 384)):
        x = torch.randn(*size, generator=generator)
        with torch.inference_mode():
            got = linear(x, weight, bias)
        torch.testing.assert_close(got, x @ weight.T + bias, rtol=1e-5, atol=1e-4)
    assert shapes == [(8, 384), (192, 384), (128, 384)]  # from 5 rows, padded to few row counts
    with torch.inference_mode():  # a dtype oneDNN's product does not take: torch's default answers
        doubles = torch.randn(ONEDNN_MIN_ROWS, 8, dtype=torch.float64, generator=generator)
        torch.testing.assert_close(linear(doubles, torch.eye(8, dtype=torch.float64), None), doubles)
    x = torch.randn(2, 20, 384, generator=generator, requires_grad=True)
    linear(x, weight, bias).sum().backward()  # with gradients on it is torch's own product, which has them
    assert x.grad is not None
    with torch.inference_mode(), default_gemm():
        linear(torch.randn(50, 384), weight, bias)
    assert len(shapes) == 3 + 1  # the refused float64 call was tried once; default_gemm used none


def test_onednn_sees_a_bounded_number_of_row_counts() -> None:
    # oneDNN keeps memory for every shape it sees: a session's prompts of every length must not grow the manager.
    counts = {padded_rows(rows) for rows in range(ONEDNN_MIN_ROWS, 3329)}  # up to 13 prompts of 256 tokens
    assert len(counts) <= 16 + 3328 // 32
    assert all(0 <= padded_rows(r) - r < (4 if r < 64 else 32) for r in range(ONEDNN_MIN_ROWS, 3329))


def test_the_encoders_products_go_through_onednn(monkeypatch: pytest.MonkeyPatch, folder: Path) -> None:
    shapes = _counting(monkeypatch)
    enc = FastTokenizer(folder)(TEXTS[:2], padding=True, truncation=True, max_length=128, return_tensors="pt")
    with torch.inference_mode():
        base_encoder(folder)(enc["input_ids"], enc["attention_mask"])
    assert len(shapes) == 6 * 6  # six products in each of the six layers


def test_an_encoder_that_is_no_gelu_bert_is_refused(tmp_path: Path, folder: Path) -> None:
    text = (folder / "config.json").read_text().replace('"gelu"', '"relu"')
    (tmp_path / "config.json").write_text(text)
    with pytest.raises(ValueError, match="hidden_act 'relu'"):
        BertShape.read(tmp_path)


def test_a_lora_pair_without_its_weight_is_refused() -> None:
    weights = {"encoder.layer.0.attention.self.query.weight": torch.zeros(4, 4)}
    pair = {"A.weight": torch.ones(2, 4), "B.weight": torch.ones(4, 2)}
    adapter = {f"base_model.model.encoder.layer.0.attention.self.query.lora_{k}": v for k, v in pair.items()}
    merged = merge_lora(weights, adapter, 0.5)
    assert torch.equal(merged["encoder.layer.0.attention.self.query.weight"], torch.full((4, 4), 1.0))
    assert torch.equal(weights["encoder.layer.0.attention.self.query.weight"], torch.zeros(4, 4))  # not in place
    stray = {k.replace("query", "keyx"): v for k, v in adapter.items()}
    with pytest.raises(ValueError, match="keyx"):
        merge_lora(weights, stray, 0.5)
    with pytest.raises(ValueError, match="parts"):
        merge_lora(weights, dict(list(adapter.items())[:1]), 0.5)
