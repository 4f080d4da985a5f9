"""The SLM mission manager on Zeno: the real manager, ModelPlanner, prompts, confidence code, trees and
simulator; only the neural planner is replaced by readable rules over the prompt."""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import pytest

from mmframework.manager import MissionManager, ScriptedOperator
from mmframework.manager.session import open_manager
from mmframework.planner.backend import OneOf, OutputConstraint
from mmframework.planning import ModelPlanner
from mmframework.plugins import PluginHost


@dataclass(frozen=True)
class Rule:
    """Answer ``plan`` when the prompt's command matches ``command`` and the whole prompt matches ``context``."""

    command: str
    plan: str
    context: str = ""


class RuleModel:
    """A ``PlannerModel`` answering by the first matching rule; self-reflection prompts get ``1.0``."""

    def __init__(self, rules: Sequence[Rule]) -> None:
        self.rules = list(rules)
        self.prompts: list[str] = []

    def generate(
        self,
        prompts: Sequence[str],
        *,
        constraint: OutputConstraint | None,
        temperature: float = 0.0,
        seed: int | None = None,
    ) -> list[str]:
        self.prompts.extend(prompts)
        out = []
        for prompt in prompts:
            if isinstance(constraint, OneOf) or "Answer only with:" in prompt:
                out.append("1.0")
                continue
            match = re.search(r"^Command: (.*)$", prompt, flags=re.MULTILINE)
            command = match.group(1).lower() if match else ""
            rule = next((r for r in self.rules if re.search(r.command, command) and re.search(r.context, prompt)), None)
            out.append(rule.plan if rule is not None else "skip")
        return out

    def save(self, directory: Path) -> None:
        directory.mkdir(parents=True, exist_ok=True)


RULES = [
    Rule("waypoint|received", "skip", context=r"(?m)^Repeat mission: no"),
    Rule("waypoint|received", "go to received goal"),
    Rule("gate", "cross gate"),
    Rule("buoy area|map", "map buoy area B", context=r"Failure context: Mission 'map buoy area A' failed"),
    Rule("buoy area|map", "map buoy area A"),
    Rule("move", "make move B", context=r"Failure context: Mission 'make move black A' failed"),
    Rule("move", "make move B", context=r"(?m)^Repeat mission: no"),
    Rule("move", "make move A"),
    Rule("stop|halt", "stop_mission"),
]

OPENED: list[MissionManager] = []


@pytest.fixture
def opened() -> Iterator[None]:
    yield
    while OPENED:
        OPENED.pop().close()


def manager_for(
    host: PluginHost, tmp_path: Path, answers: Sequence[str] = (), *, resume: bool = False
) -> tuple[MissionManager, RuleModel]:
    spec = host.load_vehicle("zeno_ros")
    model = RuleModel(RULES)
    manager = open_manager(
        host,
        "zeno_ros",
        session_dir=tmp_path / "session",
        planner=ModelPlanner(host.vehicle_for(spec), model),
        operator=ScriptedOperator(answers),
        resume=resume,
    )
    OPENED.append(manager)
    return manager, model


def statuses(outcome: object) -> list[str]:
    return [f"{t.tag}:{t.status}" for t in getattr(outcome, "tasks", [])]


@pytest.mark.usefixtures("opened")
def test_map_buoy_area_a_fails_and_the_failure_prompt_from_the_mission_log_plans_b(
    plugin_host: PluginHost, tmp_path: Path
) -> None:
    manager, model = manager_for(plugin_host, tmp_path)
    assert manager.handle("map the buoy area").plan == ("map buoy area A",)
    failure_prompts = [p for p in model.prompts if "Failure context:" in p]
    assert failure_prompts, "no failure prompt was built"
    prompt = failure_prompts[0]
    # The thesis's format (eq. 7), with the events the tree really logged.
    assert "Failure context: Mission 'map buoy area A' failed." in prompt
    assert "Mission 1 started. | Mission reset initiated. | Map area mission started." in prompt
    assert "Mission FAILED - 0 of 3 buoys found | The mission failed." in prompt
    assert "Remaining missions were: none." in prompt
    assert manager.completed == ["map buoy area B"]
    assert set(manager.memory["buoys_found"]) == {"red", "white", "black"}


@pytest.mark.usefixtures("opened")
def test_plan_b_is_run_after_plan_a_fails(plugin_host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(plugin_host, tmp_path)
    outcome = manager.handle("map the buoy area")
    assert outcome.status == "done" and outcome.replans == 1
    assert statuses(outcome) == ["map buoy area A:FAILURE", "map buoy area B:SUCCESS"]


@pytest.mark.usefixtures("opened")
def test_make_move_a_expands_to_the_three_colour_moves(plugin_host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(plugin_host, tmp_path)
    manager.handle("map the buoy area")
    outcome = manager.handle("perform the moves for each buoy")
    assert outcome.plan == ("make move A",)
    assert statuses(outcome) == ["make move black A:SUCCESS", "make move red A:SUCCESS", "make move white A:SUCCESS"]


@pytest.mark.usefixtures("opened")
def test_a_resumed_session_moves_around_the_buoys_the_saved_one_found_and_keeps_its_missions_for_the_plot(
    plugin_host: PluginHost, tmp_path: Path
) -> None:
    first, _ = manager_for(plugin_host, tmp_path)
    first.handle("map the buoy area")
    saved = first.executor.world
    first.close()
    # A fresh world knows no buoy: without the saved snapshot "make move black A" would search and fail.
    resumed, _ = manager_for(plugin_host, tmp_path, resume=True)
    world = resumed.executor.world
    assert world.sim.state.position == saved.sim.state.position and world.sim.time == saved.sim.time
    assert [(b.id, b.position) for b in world.objects.found] == [(b.id, b.position) for b in saved.objects.found]
    # What the plot of the resumed session draws: the saved missions, their marks and the track.
    assert [(m.tag, m.status, m.simm) for m in world.history] == [(m.tag, m.status, m.simm) for m in saved.history]
    assert world.marks == saved.marks and world.sim.track == saved.sim.track
    assert world.mission is None  # nothing runs in a resumed world
    outcome = resumed.handle("perform the moves for each buoy")
    assert statuses(outcome) == ["make move black A:SUCCESS", "make move red A:SUCCESS", "make move white A:SUCCESS"]
    assert [m.tag for m in world.history][:2] == ["map buoy area A", "map buoy area B"] and len(world.history) == 5
    times = [p.time for p in world.sim.track]
    assert times[: len(saved.sim.track)] == [p.time for p in saved.sim.track] and times == sorted(times)
    assert len(world.marks) > len(saved.marks)


@pytest.mark.usefixtures("opened")
def test_a_saved_world_that_does_not_fit_is_a_one_line_error(plugin_host: PluginHost, tmp_path: Path) -> None:
    import json

    from mmframework.errors import MmfError

    first, _ = manager_for(plugin_host, tmp_path)
    first.handle("map the buoy area")
    first.close()
    state_file = tmp_path / "session" / "state.json"
    saved = json.loads(state_file.read_text())
    del saved["world"]["pose"]  # hand-edited
    state_file.write_text(json.dumps(saved))
    with pytest.raises(MmfError, match=r"state\.json: the saved world does not fit this world \(KeyError\('pose'\)\)"):
        manager_for(plugin_host, tmp_path, resume=True)


@pytest.mark.usefixtures("opened")
def test_make_move_a_failing_replans_make_move_b_with_the_remaining_moves(
    plugin_host: PluginHost, tmp_path: Path
) -> None:
    manager, model = manager_for(plugin_host, tmp_path)
    outcome = manager.handle("perform the moves for each buoy")
    assert statuses(outcome) == [
        "make move black A:FAILURE",
        "make move black B:SUCCESS",
        "make move red B:SUCCESS",
        "make move white B:SUCCESS",
    ]
    prompt = next(p for p in model.prompts if "Failure context:" in p)
    assert "Buoy not in memory - executing FindBuoy mission... |" in prompt
    assert "Remaining missions were: make move red A, make move white A." in prompt


@pytest.mark.usefixtures("opened")
def test_repeat_question_on_a_completed_mission_and_no_replans(plugin_host: PluginHost, tmp_path: Path) -> None:
    manager, model = manager_for(plugin_host, tmp_path, answers=["no, skip it"])
    assert manager.handle("go to the received goal").status == "done"
    again = manager.handle("reach the waypoint")
    assert again.repeat_asked and again.status == "skipped" and again.tasks == []
    repeat = [p for p in model.prompts if "Repeat mission:" in p]
    assert repeat and "Previous response: go to received goal" in repeat[0]
    assert "Previous missions: go to received goal" in repeat[0]


@pytest.mark.usefixtures("opened")
def test_repeat_answered_yes_runs_the_mission_again(plugin_host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(plugin_host, tmp_path, answers=["yes"])
    manager.handle("go to the received goal")
    again = manager.handle("go to the received goal")
    assert again.repeat_asked and statuses(again) == ["go to received goal:SUCCESS"]


@pytest.mark.usefixtures("opened")
def test_an_alias_counts_as_completed_when_all_its_moves_are(plugin_host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(plugin_host, tmp_path, answers=["no, use plan B"])
    manager.handle("map the buoy area")
    manager.handle("perform the moves for each buoy")
    again = manager.handle("perform the moves for each buoy")
    assert again.repeat_asked
    assert again.plan == ("make move B",)
    assert statuses(again) == ["make move black B:SUCCESS", "make move red B:SUCCESS", "make move white B:SUCCESS"]


@pytest.mark.usefixtures("opened")
def test_stop_mission_stops_the_guidance_and_runs_no_tree(plugin_host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(plugin_host, tmp_path)
    outcome = manager.handle("stop the mission")
    assert outcome.plan == ("stop_mission",)
    assert outcome.status == "stopped" and outcome.tasks == []
    assert manager.completed == []


@pytest.mark.usefixtures("opened")
def test_skip_runs_nothing(plugin_host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(plugin_host, tmp_path)
    outcome = manager.handle("inspect the pipeline structure")
    assert outcome.status == "skipped" and outcome.tasks == []
