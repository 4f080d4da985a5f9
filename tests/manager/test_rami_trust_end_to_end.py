"""Out-of-domain requests and confirm-always operations reach the operator, on a small, really trained planner.

The whole stack, no stand-ins: `mmf train` (one epoch, six examples per batch), `mmf calibrate` (the decision
fitted on cases of the validation split), then scripted `mmf run` sessions under the fitted decision. The
out-of-domain question comes from the fitted decision (a command below the fitted novelty limit is asked about
as novel), not from a word list. A one-epoch model plans `clear memory` for nothing, so the confirm-always
question is shown on a session resumed with `clear memory` queued (a session killed before it ran): the manager
asks the script's operator before running it, and the scripted no drops it.
"""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import pytest
import yaml

from mmframework.cli import main
from mmframework.dataset import build_dataset
from mmframework.manager.session_log import read_session_log
from mmframework.manager.state import ManagerState, PendingTask
from mmframework.plugins import make_host
from mmframework.training import TrainOverrides, apply_overrides

OUT_OF_DOMAIN = [
    "whats the weather gonna be like tmrw",
    "open the garage door",
    "qwzx plorf vlimt grabnik",
    "fly up to 100 metres altitude",
]
NEVER_CONFIRMED = ["no, that was not meant for you", "no", "no", "never mind"]
SMALL = ["--epochs", "1", "--examples-per-batch", "6"]


def write_dev_set(path: Path) -> None:
    """The classic cases of the small model's validation split, in the external test-file format."""
    host = make_host()
    spec = apply_overrides(host.load_vehicle("rami_poc"), TrainOverrides(epochs=1, examples_per_batch=6))
    records = [r for r in build_dataset(host.vehicle_for(spec)).val if r.prompt_type == "classic"]
    lines = [json.dumps({"command": r.command, "memory": r.memory, "expected": r.target.split(", ")}) for r in records]
    path.write_text("\n".join(lines) + "\n")


def serve(tmp_path: Path, name: str, script: dict[str, object], *extra: str) -> list[list[dict[str, object]]]:
    """Run a scripted session; the session log's events, split per command (the resumed queue first)."""
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(script))
    session = tmp_path / name
    args = ["run", "rami_poc", "--script", str(path), "--session-dir", str(session), "--decision", "fitted", *extra]
    assert main(args) == 0
    events = read_session_log(session / "session.jsonl")
    starts = [0] + [i for i, e in enumerate(events) if e["kind"] == "command"] + [len(events)]
    return [events[a:b] for a, b in itertools.pairwise(starts)]


@pytest.mark.slow
def test_out_of_domain_and_confirm_always_each_ask_the_operator(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setenv("MMF_CACHE_DIR", str(tmp_path / "cache"))
    assert main(["train", "rami_poc", *SMALL]) == 0
    dev = tmp_path / "dev.jsonl"
    write_dev_set(dev)
    assert main(["calibrate", "rami_poc", "--dev", str(dev)]) == 0
    assert "novelty limit" in capsys.readouterr().out
    (folder,) = (tmp_path / "cache").glob("rami_poc-*")
    assert (folder / "novelty.npz").is_file()
    limit = json.loads((folder / "decision.json").read_text())["novelty_limit"]
    assert limit is not None

    # Out-of-domain requests: nothing runs; each one not planned as skip is asked about, as a novel request.
    steps = [{"command": c, "answers": NEVER_CONFIRMED} for c in OUT_OF_DOMAIN]
    _, *served = serve(tmp_path, "ood", {"name": "out of domain", "vehicle": "rami_poc", "steps": steps})
    assert [s[0]["text"] for s in served] == OUT_OF_DOMAIN
    asked = 0
    for events in served:
        assert not [e for e in events if e["kind"] == "task_start"]
        first = next(e for e in events if e["kind"] == "plan")
        if first["decision"]["action"] == "skip":  # skip runs nothing and needs no question
            continue
        assert first["decision"]["action"] == "clarify", first
        if first["similarity"] >= limit:  # near the writers' refusals the model trained on: asked for its score
            continue
        assert "novel_request" in [r["code"] for r in first["decision"]["reasons"]]
        question = next(e for e in events if e["kind"] == "clarify")
        assert "unlike anything trained on" in question["question"]
        asked += 1
    assert asked >= 1

    # clear memory, queued when the session stopped: resumed, it asks first; the scripted no drops it.
    session = tmp_path / "resumed"
    memory = {"yellow_buoys": 2, "target_acquired": True}
    ManagerState(memory, [], [PendingTask("clear memory", "clear the memory")]).save(session / "state.json")
    script = {"name": "resumed", "vehicle": "rami_poc", "default_answer": "no", "steps": [{"command": "stop"}]}
    queue, _ = serve(tmp_path, "resumed", script, "--resume")
    (confirm,) = [e for e in queue if e["kind"] == "confirm"]
    assert confirm["tag"] == "clear memory" and confirm["answer"] == "no" and confirm["run"] is False
    assert not [e for e in queue if e["kind"] == "task_start"]
    state = json.loads((session / "state.json").read_text())
    assert state["memory"]["yellow_buoys"] == 2 and state["pending"] == []
