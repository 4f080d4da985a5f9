"""OC/SRC/CS through a deterministic planner: exact values and the number of generate calls."""

from __future__ import annotations

import pytest

from mmframework.confidence.decision import decide, thesis_policy
from mmframework.confidence.paraphrase import LexicalParaphraser, ModelParaphraser
from mmframework.confidence.scorer import ConfidenceRequest, score_confidence, score_confidence_batch
from mmframework.errors import MmfError
from mmframework.memory import MissionMemory
from mmframework.planner.backend import OneOf, TagSequence
from mmframework.planner.plan import Plan
from mmframework.planning import ModelPlanner, PlanRequest
from mmframework.plugins import PluginHost
from mmframework.prompts import build_prompt
from mmframework.spec.models import VehicleSpec
from mmframework.testing.lookup import LookupPlanner


class FixedParaphraser:
    """Returns the given variants, whatever the command."""

    def __init__(self, oc: list[str], src: list[str]) -> None:
        self.oc, self.src = oc, src

    def paraphrase(self, command: str, n: int, *, temperature: float, seed: int) -> list[str]:
        return list(self.oc if temperature > 0.5 else self.src)[:n]


OC_VARIANTS = ["v1", "v2", "v3", "v4", "v5", "v6", "v7"]
SRC_VARIANTS = ["s1", "s2", "s3", "s4", "s5"]


def test_exact_scores(toy_spec: VehicleSpec, host: PluginHost) -> None:
    # 5 of 7 variants give the original plan; answers 1.0, 1.0, 0.5, 0.0 and one unparseable (0.5).
    plans = {v: "pass through" for v in OC_VARIANTS[:5]} | {"v6": "surface", "v7": "catch ring"}
    reflections = {"s1": "1.0", "s2": "1.0", "s3": "0.5", "s4": "0.0", "s5": "maybe"}
    planner = LookupPlanner(plans=plans, reflections=reflections)
    memory = MissionMemory(toy_spec, {"buoys_found": 2})
    conf = score_confidence(
        host.vehicle_for(toy_spec),
        planner,
        memory,
        "cross the gate",
        Plan.parse("pass through"),
        paraphraser=FixedParaphraser(OC_VARIANTS, SRC_VARIANTS),
        constrained=False,
    )
    assert conf.oc == pytest.approx(500 / 7)
    assert conf.src == pytest.approx(60.0)  # (1 + 1 + 0.5 + 0 + 0.5) / 5
    assert conf.cs == pytest.approx(0.8 * 500 / 7 + 0.2 * 60.0)
    verdict = decide(("pass through",), (), thesis_policy(toy_spec), oc=conf.oc, src=conf.src)
    assert verdict.action == "execute"  # CS 69 clears the toy spec's threshold
    assert conf.src_certainties == (1.0, 1.0, 0.5, 0.0, 0.5)
    assert [p.text for p in conf.oc_plans[-2:]] == ["surface", "catch ring"]


def test_low_cs_asks_for_clarification(toy_spec: VehicleSpec, host: PluginHost) -> None:
    planner = LookupPlanner(default_plan="surface", default_reflection="0.0")
    conf = score_confidence(
        host.vehicle_for(toy_spec),
        planner,
        MissionMemory(toy_spec),
        "cross the gate",
        Plan.parse("pass through"),
        paraphraser=FixedParaphraser(OC_VARIANTS, SRC_VARIANTS),
    )
    assert (conf.oc, conf.src, conf.cs) == (0.0, 0.0, 0.0)
    verdict = decide(("pass through",), (), thesis_policy(toy_spec), oc=conf.oc, src=conf.src)
    assert verdict.action == "clarify"
    assert [r.code for r in verdict.reasons] == ["low_confidence"]


def test_a_greedy_scored_plan_takes_two_generate_calls(toy_spec: VehicleSpec, host: PluginHost) -> None:
    # With greedy OC plans (the thesis's), the plan is decoded in the OC call.
    spec = _confidence(toy_spec, oc_plan_temperature=0.0)
    planner = LookupPlanner(plans={"cross the gate": "pass through"})
    result = ModelPlanner(host.vehicle_for(spec), planner, seed=3).plan(
        MissionMemory(spec, {"buoys_found": 2}), PlanRequest("cross the gate"), score=True
    )
    assert len(planner.calls) == 2
    plan_and_oc_call, src_call = planner.calls
    # the plan's prompt first, then at most one prompt per variant; repeats are not decoded again
    assert plan_and_oc_call.prompts[0] == result.prompt
    assert 1 <= len(plan_and_oc_call.prompts) <= 1 + spec.confidence.n_oc
    assert len(set(plan_and_oc_call.prompts)) == len(plan_and_oc_call.prompts)
    assert 1 <= len(src_call.prompts) <= spec.confidence.n_src
    assert isinstance(plan_and_oc_call.constraint, TagSequence)
    assert src_call.constraint == OneOf(("1.0", "0.5", "0.0"))
    assert result.text == "pass through" and result.cs is not None
    assert all("pass through" in p for p in src_call.prompts)  # the plan just decoded is reflected on


def test_sampled_oc_plans_keep_the_plan_greedy(toy_spec: VehicleSpec, host: PluginHost) -> None:
    planner = LookupPlanner(plans={"cross the gate": "pass through"})
    result = ModelPlanner(host.vehicle_for(toy_spec), planner).plan(
        MissionMemory(toy_spec), PlanRequest("cross the gate"), score=True
    )
    plan_call, oc_call, src_call = planner.calls
    assert plan_call.prompts == (result.prompt,) and plan_call.temperature == 0.0
    assert oc_call.temperature == toy_spec.confidence.oc_plan_temperature > 0
    assert len(oc_call.prompts) == toy_spec.confidence.n_oc  # a sampled variant is a fresh draw, repeated or not
    assert src_call.temperature == 0.0 and result.text == "pass through"


def test_an_unscored_plan_takes_one_call(toy_spec: VehicleSpec, host: PluginHost) -> None:
    planner = LookupPlanner(plans={"cross the gate": "pass through"})
    result = ModelPlanner(host.vehicle_for(toy_spec), planner).plan(
        MissionMemory(toy_spec), PlanRequest("cross the gate"), score=False
    )
    assert len(planner.calls) == 1 and result.text == "pass through" and result.cs is None


def test_batch_scores_many_requests_in_two_calls(toy_spec: VehicleSpec, host: PluginHost) -> None:
    planner = LookupPlanner()
    memory = MissionMemory(toy_spec)

    def prompt_for(command: str) -> str:
        return build_prompt(host.vehicle_for(toy_spec), memory, command)

    requests = [
        ConfidenceRequest(c, Plan.parse("skip"), prompt_for) for c in ("surface", "catch the ring", "cross the gate")
    ]
    results = score_confidence_batch(
        toy_spec, planner, requests, paraphraser=LexicalParaphraser(toy_spec), constraint=None
    )
    assert len(planner.calls) == 2
    assert len(planner.calls[0].prompts) <= 3 * 7
    assert all(len(r.oc_plans) == 7 and len(r.src_answers) == 5 for r in results)
    assert [r.oc for r in results] == [100.0, 100.0, 100.0]
    assert planner.calls[1].constraint is None


def test_variant_prompts_refilter_the_context(toy_spec: VehicleSpec, host: PluginHost) -> None:
    planner = LookupPlanner()
    memory = MissionMemory(toy_spec, {"buoys_found": 1, "ring_caught": True})
    para = FixedParaphraser(["cross the gate", "catch the ring"], ["surface"])
    score_confidence(
        host.vehicle_for(toy_spec), planner, memory, "cross the gate", Plan.parse("pass through"), paraphraser=para
    )
    gate_prompt, ring_prompt = planner.calls[0].prompts
    assert "1 yellow buoys" in gate_prompt and "The ring" not in gate_prompt
    assert "The ring is caught" in ring_prompt


def test_spec_paraphraser_comes_from_the_registry(toy_spec: VehicleSpec, host: PluginHost) -> None:
    spec = toy_spec.model_copy(update={"confidence": toy_spec.confidence.model_copy(update={"paraphraser": "nope"})})
    with pytest.raises(MmfError, match=r"unknown paraphraser 'nope' \(known: lexical, model\)"):
        score_confidence(host.vehicle_for(spec), LookupPlanner(), MissionMemory(spec), "surface", Plan.parse("surface"))


def test_model_paraphraser_samples_the_planner(toy_spec: VehicleSpec, host: PluginHost) -> None:
    planner = LookupPlanner(paraphrases={"cross the gate": "go through the gate"})
    spec = toy_spec.model_copy(update={"confidence": toy_spec.confidence.model_copy(update={"paraphraser": "model"})})
    result = ModelPlanner(host.vehicle_for(spec), planner).plan(
        MissionMemory(spec), PlanRequest("cross the gate"), score=True
    )
    # one call per variant set, all variants in one batch: OC variants, SRC variants, plan, OC, SRC
    assert len(planner.calls) == 5
    sampled = planner.calls[0]
    assert sampled.constraint is None and sampled.temperature == pytest.approx(0.9)
    assert result.details["oc_variants"] == ["go through the gate"] * spec.confidence.n_oc


def test_model_paraphraser_keeps_keywords_at_low_temperature(toy_spec: VehicleSpec) -> None:
    planner = LookupPlanner(paraphrases={"cross the gate": "cross the portal"})
    variants = ModelParaphraser(toy_spec, planner).paraphrase("cross the gate", 3, temperature=0.9, seed=1)
    assert variants == ["cross the gate"] * 3


def _confidence(spec: VehicleSpec, **update: object) -> VehicleSpec:
    return spec.model_copy(update={"confidence": spec.confidence.model_copy(update=update)})


def test_repeated_variants_are_decoded_once_when_greedy(toy_spec: VehicleSpec, host: PluginHost) -> None:
    toy_spec = _confidence(toy_spec, oc_plan_temperature=0.0)
    planner = LookupPlanner(plans={"cross the gate": "pass through", "v1": "surface"})
    para = FixedParaphraser(["cross the gate", "v1", "v1", "cross the gate", "v1", "v1", "v1"], ["s1"] * 5)
    memory = MissionMemory(toy_spec, {"buoys_found": 2})
    prompt = build_prompt(host.vehicle_for(toy_spec), memory, "cross the gate")

    def prompt_for(command: str) -> str:
        return build_prompt(host.vehicle_for(toy_spec), memory, command)

    (conf,) = score_confidence_batch(
        toy_spec,
        planner,
        [ConfidenceRequest("cross the gate", Plan.parse("pass through"), prompt_for, prompt)],
        paraphraser=para,
        constraint=None,
    )
    assert [len(c.prompts) for c in planner.calls] == [1, 1]  # "v1" once; the original prompt reused
    assert [p.text for p in conf.oc_plans] == ["pass through", *["surface"] * 2, "pass through", *["surface"] * 3]
    assert conf.oc == pytest.approx(200 / 7)
    assert len(conf.src_answers) == 5


def test_sampled_oc_plans_decode_every_variant(toy_spec: VehicleSpec, host: PluginHost) -> None:
    # With oc_plan_temperature the OC plans are draws: a repeated variant and the original command
    # are decoded again, at that temperature, in the same single call.
    sampled = _confidence(toy_spec, oc_plan_temperature=1.0)
    planner = LookupPlanner(plans={"cross the gate": "pass through", "v1": "surface"})
    para = FixedParaphraser(["cross the gate", "v1", "v1", "cross the gate", "v1", "v1", "v1"], ["s1"] * 5)
    memory = MissionMemory(sampled, {"buoys_found": 2})

    def prompt_for(command: str) -> str:
        return build_prompt(host.vehicle_for(sampled), memory, command)

    (conf,) = score_confidence_batch(
        sampled,
        planner,
        [ConfidenceRequest("cross the gate", Plan.parse("pass through"), prompt_for, prompt_for("cross the gate"))],
        paraphraser=para,
        constraint=None,
        seed=4,
    )
    oc_call, src_call = planner.calls
    assert len(oc_call.prompts) == 7 and (oc_call.temperature, oc_call.seed) == (1.0, 6)
    assert src_call.temperature == 0.0
    assert conf.oc == pytest.approx(200 / 7)
