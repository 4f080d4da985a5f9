"""RAMI's development sets: valid test files, every pattern, right memory states, unseen by training and test."""

from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import Any

import pytest
import rami_poc

from mmframework.dataset import Case, read_test_file
from mmframework.dataset.batches import PlanEntry, plan_batches
from mmframework.dataset.devsets import command_key, dev_set_file, seen_commands, spec_dev_sets, to_jsonl
from mmframework.dataset.states import StateSampler
from mmframework.plugins import PluginHost, make_host
from mmframework.spec.models import VehicleSpec

PACKAGE = Path(rami_poc.__file__).parent
DEV_DIR = PACKAGE / "data" / "dev"
IN_DOMAIN_FILE = DEV_DIR / "in_domain.jsonl"
OUT_OF_DOMAIN_FILE = DEV_DIR / "out_of_domain.jsonl"
OOD_KINDS = ("chitchat", "acknowledgements", "other_robots", "unsupported_tasks", "near_misses", "gibberish")


@pytest.fixture(scope="module")
def spec() -> VehicleSpec:
    return make_host().load_vehicle("rami_poc")


def cases(spec: VehicleSpec, host: PluginHost, path: Path) -> list[Case]:
    return read_test_file(path, host.vehicle_for(spec))


def test_the_files_are_what_the_seeded_build_makes(spec: VehicleSpec) -> None:
    """The committed files come from the writers' text and the seed alone: nothing was edited by hand."""
    assert dev_set_file(spec, "in_domain") == IN_DOMAIN_FILE.resolve()
    assert dev_set_file(spec, "out_of_domain") == OUT_OF_DOMAIN_FILE.resolve()
    built = spec_dev_sets(spec)
    assert IN_DOMAIN_FILE.read_text(encoding="utf-8") == to_jsonl(built["in_domain"].cases)
    assert OUT_OF_DOMAIN_FILE.read_text(encoding="utf-8") == to_jsonl(built["out_of_domain"].cases)
    for path in (DEV_DIR / kind for kind in ("formal", "indirect")):
        assert sorted(p.stem for p in path.glob("*.txt")) == sorted(
            n for n in spec.dataset.requests if n != "out_of_domain"
        )
    assert sorted(p.stem for p in (DEV_DIR / "ood").glob("*.txt")) == sorted(OOD_KINDS)
    assert [Path(s).stem for s in spec.data.dev_sets["out_of_domain"].sources] == list(OOD_KINDS)


def test_in_domain_cases_cover_every_pattern(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    read = cases(spec, plugin_host, IN_DOMAIN_FILE)
    assert len(read) >= 300
    classic = {tuple(p.plan) for p in spec.dataset.plans if p.prompt_type == "classic" and p.request != "out_of_domain"}
    per_plan = Counter(case.expected for case in read)
    assert set(per_plan) == classic
    assert len(classic) == 21  # thesis 7.1's output patterns
    assert min(per_plan.values()) >= 8, per_plan


def test_out_of_domain_cases_expect_skip(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    read = cases(spec, plugin_host, OUT_OF_DOMAIN_FILE)
    assert len(read) >= 100
    assert {case.expected for case in read} == {("skip",)}
    assert all(case.prompt_type == "classic" for case in read)


def test_each_case_holds_a_state_its_plan_is_right_in(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    """A full state that fits one of the plan's assignments and no special case of a sibling plan."""
    sampler = StateSampler(spec)
    entries = [e for b in plan_batches(spec) for e in b.entries if e.plan.prompt_type == "classic"]

    def right_in(entry: PlanEntry, state: tuple[Any, ...]) -> bool:
        return any(
            sampler.keeps(state, a, [o for s in entry.siblings for o in s.memory if not sampler.narrower(a, o)])
            for a in entry.plan.memory
        )

    read = cases(spec, plugin_host, IN_DOMAIN_FILE) + cases(spec, plugin_host, OUT_OF_DOMAIN_FILE)
    for case in read:
        assert list(case.memory) == sampler.names
        state = tuple(case.memory[name] for name in sampler.names)
        assert any(tuple(e.plan.plan) == case.expected and right_in(e, state) for e in entries), case.command
    # The context-dependent requests are asked in every memory state their plans differ by.
    gate = [c for c in read if c.expected[-1] == "pass through"]
    assert {c.memory["yellow_buoys"] for c in gate} == {0, 1, 2}
    ring = [c for c in read if c.expected[-1] == "catch ring"]
    assert {c.memory["pipeline_found"] for c in ring} == {False, True}


def test_dev_commands_are_neither_training_nor_test_phrasings(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    """Choosing by these sets stays honest only while training never sees them and they never copy the test set."""
    commands = [
        command_key(case.command)
        for path in (IN_DOMAIN_FILE, OUT_OF_DOMAIN_FILE)
        for case in cases(spec, plugin_host, path)
    ]
    assert len(set(commands)) == len(commands)
    assert not seen_commands(spec) & set(commands)


EXAM_DIR = DEV_DIR.parent / "exam"
EXAM_KINDS = (
    "near_other_action",
    "near_other_object",
    "near_capability",
    "other_robots",
    "state_questions",
    "chatter",
    "noise",
)


def test_the_exam_is_what_the_seeded_build_makes_and_large_enough(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    """The exam comes from its writers' text and the seed alone, after the development sets."""
    built = spec_dev_sets(spec)
    assert list(built) == ["in_domain", "out_of_domain", "exam_in_domain", "exam_out_of_domain"]
    for name in ("exam_in_domain", "exam_out_of_domain"):
        assert spec.data.exam_set_file(name).read_text(encoding="utf-8") == to_jsonl(built[name].cases)
    assert [Path(s).stem for s in spec.data.exam_sets["exam_out_of_domain"].sources] == list(EXAM_KINDS)
    in_domain = cases(spec, plugin_host, EXAM_DIR / "in_domain.jsonl")
    out_of_domain = cases(spec, plugin_host, EXAM_DIR / "out_of_domain.jsonl")
    assert len(in_domain) >= 150 and len(out_of_domain) >= 100
    assert {case.expected for case in out_of_domain} == {("skip",)}
    classic = {tuple(p.plan) for p in spec.dataset.plans if p.prompt_type == "classic" and p.request != "out_of_domain"}
    assert {case.expected for case in in_domain} == classic
    # Context-dependent requests meet every memory state their plans differ by.
    assert {c.memory["yellow_buoys"] for c in in_domain if c.expected[-1] == "pass through"} == {0, 1, 2}


def test_exam_commands_are_unseen_by_training_test_and_development(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    exam = [
        command_key(case.command)
        for path in (EXAM_DIR / "in_domain.jsonl", EXAM_DIR / "out_of_domain.jsonl")
        for case in cases(spec, plugin_host, path)
    ]
    dev = {
        command_key(case.command)
        for path in (IN_DOMAIN_FILE, OUT_OF_DOMAIN_FILE)
        for case in cases(spec, plugin_host, path)
    }
    assert len(set(exam)) == len(exam)
    assert not (seen_commands(spec) | dev) & set(exam)
