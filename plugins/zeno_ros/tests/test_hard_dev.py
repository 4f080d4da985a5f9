"""The hard development set: a valid test file, every classic request group, unseen by training and test."""

from __future__ import annotations

from importlib.resources import as_file, files
from pathlib import Path

import zeno_ros

from mmframework.confidence.paraphrase import normalise_command
from mmframework.dataset import Case, read_test_file
from mmframework.dataset.devsets import dev_set_file, spec_dev_sets
from mmframework.plugins import PluginHost
from mmframework.spec.mirrors import training_variations
from mmframework.spec.models import VehicleSpec

PACKAGE = Path(zeno_ros.__file__).parent
OUT_OF_DOMAIN_FILE = PACKAGE / "data" / "dev" / "hard_dev_ood.jsonl"
OOD_KINDS = ("chitchat", "acknowledgements", "other_robots", "unsupported_tasks", "near_misses", "gibberish")


def hard_dev_cases(spec: VehicleSpec, host: PluginHost) -> list[Case]:
    with as_file(files("zeno_ros") / "data" / "dev" / "hard_dev.jsonl") as path:
        return read_test_file(path, host.vehicle_for(spec))


def test_the_spec_names_both_sets_in_build_order(spec: VehicleSpec) -> None:
    # hard_dev first: it has no sources, so it is kept as written and only filters hard_dev_ood.
    assert list(spec.data.dev_sets) == ["hard_dev", "hard_dev_ood"]
    assert not spec.data.dev_sets["hard_dev"].sources
    assert dev_set_file(spec, "hard_dev_ood") == OUT_OF_DOMAIN_FILE.resolve()
    assert [Path(s).stem for s in spec.data.dev_sets["hard_dev_ood"].sources] == list(OOD_KINDS)


def test_every_classic_request_group_has_hard_commands(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    cases = hard_dev_cases(spec, plugin_host)
    classic = [entry for entry in spec.dataset.plans if entry.prompt_type == "classic"]
    per_plan = {tuple(entry.plan): 0 for entry in classic}
    for case in cases:
        assert case.prompt_type == "classic"
        per_plan[tuple(case.expected)] += 1  # a KeyError names a plan no classic entry has
    assert len(per_plan) == 17  # thesis 7.2's output patterns
    assert min(per_plan.values()) >= 15, per_plan


def test_hard_commands_are_neither_training_nor_test_phrasings(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    """Choosing by this set stays honest only while training never sees it and it never copies the test set."""
    seen = {normalise_command(text) for texts in training_variations(spec).values() for text in texts}
    seen |= {normalise_command(text) for group in spec.dataset.requests.values() for text in group.test}
    commands = [normalise_command(case.command) for case in hard_dev_cases(spec, plugin_host)]
    assert len(set(commands)) == len(commands)
    assert not seen & set(commands)


def test_each_case_holds_a_session_state_of_its_plan(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    """The expected plan is right for the memory: each state is one its plan entry's dataset draws from."""
    states = {tuple(entry.plan): entry.memory for entry in spec.dataset.plans if entry.prompt_type == "classic"}
    for case in hard_dev_cases(spec, plugin_host):
        assert case.memory in states[tuple(case.expected)], case.command


def test_out_of_domain_file_is_what_the_seeded_build_makes(spec: VehicleSpec) -> None:
    """hard_dev_ood.jsonl comes from the writer's text and the seed alone: nothing was edited by hand."""
    from mmframework.dataset.devsets import to_jsonl

    assert list(spec_dev_sets(spec)) == ["hard_dev_ood", "exam_in_domain", "exam_out_of_domain"]
    assert OUT_OF_DOMAIN_FILE.read_text(encoding="utf-8") == to_jsonl(spec_dev_sets(spec)["hard_dev_ood"].cases)


def test_out_of_domain_cases_expect_skip_in_session_states(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    cases = read_test_file(OUT_OF_DOMAIN_FILE, plugin_host.vehicle_for(spec))
    assert len(cases) >= 100
    skip = next(p for p in spec.dataset.plans if p.prompt_type == "classic" and p.plan == ["skip"])
    for case in cases:
        assert case.expected == ("skip",)
        assert case.memory in skip.memory, case.command


def test_out_of_domain_requests_are_new(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    """Not a train or test phrasing, nor a hard_dev command, nor each other's."""
    from mmframework.dataset.devsets import command_key, seen_commands

    seen = seen_commands(spec) | {command_key(case.command) for case in hard_dev_cases(spec, plugin_host)}
    commands = [command_key(case.command) for case in read_test_file(OUT_OF_DOMAIN_FILE, plugin_host.vehicle_for(spec))]
    assert len(set(commands)) == len(commands)
    assert not seen & set(commands)


EXAM_DIR = PACKAGE / "data" / "exam"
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
    from mmframework.dataset.devsets import to_jsonl

    built = spec_dev_sets(spec)
    for name in ("exam_in_domain", "exam_out_of_domain"):
        assert spec.data.exam_set_file(name).read_text(encoding="utf-8") == to_jsonl(built[name].cases)
    assert [Path(s).stem for s in spec.data.exam_sets["exam_out_of_domain"].sources] == list(EXAM_KINDS)
    in_domain = read_test_file(EXAM_DIR / "in_domain.jsonl", plugin_host.vehicle_for(spec))
    out_of_domain = read_test_file(EXAM_DIR / "out_of_domain.jsonl", plugin_host.vehicle_for(spec))
    assert len(in_domain) >= 150 and len(out_of_domain) >= 100
    assert {case.expected for case in out_of_domain} == {("skip",)}
    classic = {tuple(e.plan) for e in spec.dataset.plans if e.prompt_type == "classic" and e.request != "out_of_domain"}
    assert {case.expected for case in in_domain} == classic
    dev = {normalise_command(c.command) for c in hard_dev_cases(spec, plugin_host)}
    dev |= {normalise_command(c.command) for c in read_test_file(OUT_OF_DOMAIN_FILE, plugin_host.vehicle_for(spec))}
    seen = {normalise_command(text) for texts in training_variations(spec).values() for text in texts}
    exam = [normalise_command(c.command) for c in in_domain + out_of_domain]
    assert len(set(exam)) == len(exam)
    assert not (seen | dev) & set(exam)
