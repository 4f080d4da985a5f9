"""Out-of-domain requests and confirm-always operations reach the operator, on a small, really trained planner.

The whole stack, no stand-ins: `mmf train` (one epoch, six examples per batch), `mmf calibrate` (the decision
fitted on the validation split), then a scripted `mmf run` under the fitted decision. The out-of-domain
question comes from the fitted decision (the command lies below the fitted novelty limit), not from a word list.
"""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import pytest
import yaml

from mmframework.cli import main
from mmframework.manager.session_log import read_session_log

OUT_OF_DOMAIN = [
    "whats the weather gonna be like tmrw",
    "open the garage door",
    "qwzx plorf vlimt grabnik",
    "fly up to 100 metres altitude",
]
NEVER_CONFIRMED = ["no, that was not meant for you", "no", "no", "never mind"]
SCRIPT = {
    "name": "trust",
    "description": "out-of-domain requests, then a request to clear the memory",
    "vehicle": "rami_poc",
    "default_answer": "yes, that is correct",
    "steps": [
        # Whatever is planned, the operator never confirms it: the dialogue ends with a request to rephrase.
        *({"command": c, "answers": NEVER_CONFIRMED} for c in OUT_OF_DOMAIN),
        # A training phrasing: its plan is clear memory, which asks before it runs (default answer: yes).
        {"command": "clear memory", "expect": ["clear memory"]},
    ],
}


@pytest.mark.slow
def test_out_of_domain_and_confirm_always_each_ask_the_operator(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setenv("MMF_CACHE_DIR", str(tmp_path / "cache"))
    assert main(["train", "rami_poc", "--epochs", "1", "--examples-per-batch", "6"]) == 0
    assert main(["calibrate", "rami_poc"]) == 0
    out, _ = capsys.readouterr()
    assert "novelty limit" in out
    (folder,) = (tmp_path / "cache").glob("rami_poc-*")
    fit = json.loads((folder / "decision.json").read_text())
    assert (folder / "novelty.npz").is_file()
    script = tmp_path / "trust.yaml"
    script.write_text(yaml.safe_dump(SCRIPT))
    session = tmp_path / "session"
    code = main(["run", "rami_poc", "--script", str(script), "--session-dir", str(session), "--decision", "fitted"])
    out, err = capsys.readouterr()
    assert code == 0, err
    events = read_session_log(session / "session.jsonl")
    starts = [i for i, e in enumerate(events) if e["kind"] == "command"] + [len(events)]
    served = [events[a:b] for a, b in itertools.pairwise(starts)]
    *ood_steps, clear = served
    assert len(ood_steps) == len(OUT_OF_DOMAIN)

    # Out-of-domain requests: nothing runs; those not planned as skip are asked about, because they are novel.
    asked = 0
    for ood in ood_steps:
        assert not [e for e in ood if e["kind"] == "task_start"], ood[0]["text"]
        first = next(e for e in ood if e["kind"] == "plan")
        assert first["similarity"] < fit["novelty_limit"], ood[0]["text"]
        if first["decision"]["action"] == "skip":  # skip runs nothing and needs no question
            continue
        assert first["decision"]["action"] == "clarify"
        assert "novel_request" in [r["code"] for r in first["decision"]["reasons"]]
        question = next(e for e in ood if e["kind"] == "clarify")
        assert "unlike anything trained on" in question["question"]
        asked += 1
    assert asked >= 1

    # clear memory: a confirm question right before it runs, answered by the script.
    plan = next(e for e in clear if e["kind"] == "plan")
    assert plan["similarity"] == pytest.approx(1.0, abs=1e-3)
    assert "clear memory" in plan["tags"]
    (confirm,) = [e for e in clear if e["kind"] == "confirm"]
    assert confirm["tag"] == "clear memory" and confirm["run"] is True
    started = [e["tag"] for e in clear if e["kind"] == "task_start"]
    assert started == ["clear memory"]
    assert clear.index(confirm) < clear.index(next(e for e in clear if e["kind"] == "task_start"))
