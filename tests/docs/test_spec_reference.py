"""docs/spec-reference.md is generated from the spec models; this fails when the committed file is stale."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmframework.docgen import link_reference, main, spec_reference
from mmframework.link.spec import ActionLinkFile, TopicLinkFile
from mmframework.spec.models import VehicleSpec

ROOT = Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "docs" / "spec-reference.md"
LINK_REFERENCE = ROOT / "docs" / "link-reference.md"


def test_committed_reference_is_up_to_date() -> None:
    assert REFERENCE.read_text(encoding="utf-8") == spec_reference(), "docs/spec-reference.md is stale: run `make docs`"


def test_committed_link_reference_is_up_to_date() -> None:
    assert LINK_REFERENCE.read_text(encoding="utf-8") == link_reference(), "docs/link-reference.md is stale"


def test_every_link_key_and_description_is_in_the_link_reference() -> None:
    text = link_reference()
    for root in (TopicLinkFile, ActionLinkFile):
        for name, info in root.model_fields.items():
            assert f"| `{name}` |" in text and (info.description or "") in text
    for path in ("`start`", "`status`", "`timeouts`", "`action`", "`feedback`", "`result`"):
        assert f"### {path}" in text
    assert "| `give_up` | one of `cancel`, `stop` |" in text and "| `deadline_s` |" in text


def test_every_top_level_key_and_description_is_in_it() -> None:
    text = spec_reference()
    for name, info in VehicleSpec.model_fields.items():
        assert f"| `{name}` |" in text and (info.description or "") in text
    for path in ("`dataset.plans[].corrections[]`", "tree node `type: behaviour`", "`steps[]`"):
        assert f"### {path}" in text


def test_check_mode_fails_on_a_stale_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "ref.md"
    out.write_text("old\n")
    assert main(["--out", str(out), "--check"]) == 1
    assert "is stale: run `make docs`" in capsys.readouterr().err
    assert main(["--out", str(out)]) == 0 and main(["--out", str(out), "--check"]) == 0
