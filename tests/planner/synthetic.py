"""A RAMI-like synthetic dataset for the backend tests and benchmarks; torch-free.

It needs no vehicle spec, so a backend can be trained and measured on its own: 22 plans, varied command phrasings,
random mission-memory contexts consistent with each plan, 70/30 classic /
clarification prompts, a separate "hard" phrasing set for testing, and optional
self-reflection prompts.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from mmframework.planner.backend import TrainExample

TAGS: tuple[str, ...] = (
    "acquire target",
    "move to waypoint",
    "find yellow buoy",
    "pass through",
    "survey",
    "map area",
    "find given pipeline",
    "check yellow pipe",
    "check main pipe",
    "close valve",
    "catch ring",
    "surface",
    "clear memory",
    "skip",
)
INSTRUCTION = (
    "Instruction: Generate a comma separated tasks sequence from the available operations to satisfy the command"
)
REFLECTION = (
    'You previously generated this plan step: "{plan}".\nQuestion: Was this step correct, not '
    "sure, or incorrect based on the available operations and current knowledge?\nAnswer only "
    "with:\n- 1.0 if correct\n- 0.5 if not sure\n- 0.0 if incorrect"
)

# request -> (easy phrasings, hard phrasings)
PHRASES: dict[str, tuple[list[str], list[str]]] = {
    "waypoint": (
        [
            "reach the waypoint",
            "go to the waypoint",
            "move to the waypoint",
            "navigate to the waypoint",
            "head to the waypoint",
            "proceed to the waypoint",
            "get to the waypoint",
            "travel to the waypoint",
            "drive to the waypoint",
            "reach the target waypoint",
            "go to the target position",
            "move to the target location",
            "navigate to the goal point",
            "head over to the waypoint",
            "make your way to the waypoint",
            "set course for the waypoint",
        ],
        [
            "I need you at the waypoint asap",
            "could you kindly relocate yourself to the waypoint",
            "waypoint, go there now",
            "bring the vehicle over to the designated waypoint",
            "let's get moving towards that waypoint we marked",
        ],
    ),
    "gate": (
        [
            "cross the gate",
            "go through the gate",
            "pass through the gate",
            "pass the gate",
            "traverse the gate",
            "get through the gate",
            "swim through the gate",
            "navigate through the gate",
            "cross the buoy gate",
            "go across the gate",
            "move through the gate",
            "transit the gate",
            "pass between the gate buoys",
            "go past the gate",
            "drive through the gate",
            "head through the gate",
        ],
        [
            "the gate is ahead, squeeze through it",
            "I want you on the other side of the gate",
            "please make a passage through that gate thing",
            "slip through the gate between the yellow buoys",
            "get yourself past the gate, thanks",
        ],
    ),
    "gate_buoys": (
        [
            "find the gate buoys",
            "locate the gate buoys",
            "search for the gate buoys",
            "look for the gate buoys",
            "detect the gate buoys",
            "spot the gate buoys",
            "find the yellow buoys",
            "locate the yellow buoys",
            "search for the yellow buoys",
            "look for the yellow buoys",
            "identify the gate buoys",
            "find the buoys of the gate",
            "track down the gate buoys",
            "find both gate buoys",
            "seek the yellow gate buoys",
            "discover the gate buoys",
        ],
        [
            "where are the yellow buoys of the gate? find them",
            "I would like the gate buoys located",
            "go hunting for those yellow gate buoys",
            "can you figure out where the gate buoys are",
            "yellow buoys of the gate: find them please",
        ],
    ),
    "survey": (
        [
            "survey",
            "do a survey",
            "perform a survey",
            "start a survey",
            "run a survey",
            "survey the area",
            "carry out a survey",
            "explore the area",
            "scan the surroundings",
            "do a general survey",
            "perform a general survey",
            "look around",
            "inspect the surroundings",
            "explore around",
            "make a survey",
            "survey the surroundings",
        ],
        [
            "have a general look around the place",
            "I want a survey of whatever is around you",
            "just roam and survey for a bit",
            "give me an overview survey of the zone",
            "scout around and see what is there",
        ],
    ),
    "map_area": (
        [
            "map the buoy area",
            "map the area with buoys",
            "create a map of the buoy area",
            "map the buoy field",
            "build a map of the buoy area",
            "chart the buoy area",
            "map the region with the buoys",
            "make a map of the buoy zone",
            "map out the buoy area",
            "map the buoys zone",
            "generate a map of the buoy area",
            "map the area of the buoys",
            "draw a map of the buoy area",
            "produce a map of the buoy area",
            "map the buoy region",
            "do mapping of the buoy area",
        ],
        [
            "I need the buoy area charted in detail",
            "put together a map where the buoys are",
            "mapping time: the buoy zone",
            "could you map that buoy region for me",
            "cartography of the buoy area please",
        ],
    ),
    "pipeline": (
        [
            "find the pipeline",
            "locate the pipeline",
            "search for the pipeline",
            "look for the pipeline",
            "detect the pipeline",
            "find the given pipeline",
            "locate the given pipeline",
            "spot the pipeline",
            "search the pipeline",
            "track the pipeline",
            "find the underwater pipeline",
            "identify the pipeline",
            "look for the given pipeline",
            "go find the pipeline",
            "seek the pipeline",
            "discover the pipeline",
        ],
        [
            "somewhere there is a pipeline, go get it located",
            "pipeline: find it",
            "I want to know where the pipeline lies",
            "hunt down that pipeline we were given",
            "could you please search around for the pipeline",
        ],
    ),
    "check_pipes": (
        [
            "check the pipes for damage",
            "inspect the pipes for damage",
            "check the pipes",
            "inspect the pipes",
            "look for damaged pipes",
            "find the damaged pipe",
            "check the yellow pipes",
            "inspect the yellow pipes",
            "examine the pipes for damage",
            "search for pipe damage",
            "check pipes for damages",
            "verify the pipes are intact",
            "check if a pipe is damaged",
            "inspect pipes for leaks",
            "look for the broken pipe",
            "examine the yellow pipes",
        ],
        [
            "are any pipes broken? check them",
            "give the pipes a once-over for damage",
            "I suspect a damaged pipe, inspect them",
            "run a damage inspection on the pipework",
            "go see whether the yellow pipes have damage",
        ],
    ),
    "valve": (
        [
            "close the valve",
            "shut the valve",
            "turn off the valve",
            "close the damaged pipe valve",
            "shut off the valve",
            "close the valve of the damaged pipe",
            "turn the valve off",
            "seal the valve",
            "close the pipe valve",
            "shut the pipe valve",
            "close valve",
            "make sure the valve is closed",
            "turn the valve to closed",
            "shut down the valve",
            "close the leaking valve",
            "block the valve",
        ],
        [
            "the valve must be shut, do it",
            "I want that valve closed right away",
            "stop the flow by closing the valve",
            "please get the valve turned off",
            "valve: close it on the broken pipe",
        ],
    ),
    "ring": (
        [
            "catch the ring",
            "grab the ring",
            "take the ring",
            "pick up the ring",
            "get the ring",
            "grasp the ring",
            "seize the ring",
            "collect the ring",
            "retrieve the ring",
            "hook the ring",
            "catch the ring on the pipe",
            "grab the ring on the damaged pipe",
            "take hold of the ring",
            "capture the ring",
            "snatch the ring",
            "fetch the ring",
        ],
        [
            "the ring on the pipe, I want it in your gripper",
            "go and get hold of that ring",
            "could you nab the ring please",
            "ring: grab it",
            "use the gripper to take the ring",
        ],
    ),
    "ring_up": (
        [
            "bring the ring up",
            "bring the ring to the surface",
            "take the ring to the surface",
            "retrieve the ring and surface",
            "grab the ring and come up",
            "bring the ring back up",
            "carry the ring to the surface",
            "recover the ring to the surface",
            "get the ring and surface",
            "lift the ring to the surface",
            "bring up the ring",
            "haul the ring up",
            "return the ring to the surface",
            "surface with the ring",
            "take the ring up",
            "fetch the ring and surface",
        ],
        [
            "I want the ring up here with me",
            "ring to the top, please",
            "come back up holding the ring",
            "the ring should end up at the surface",
            "get that ring topside",
        ],
    ),
    "surface": (
        [
            "surface",
            "go to the surface",
            "come up to the surface",
            "return to the surface",
            "emerge",
            "rise to the surface",
            "ascend to the surface",
            "resurface",
            "go up",
            "come up",
            "head to the surface",
            "surface now",
            "float up",
            "get to the surface",
            "move to the surface",
            "ascend",
        ],
        [
            "time to come up for air",
            "I want you topside now",
            "break the surface please",
            "end the dive and come up",
            "bring yourself up to the top",
        ],
    ),
    "main_pipe": (
        [
            "check the main pipe",
            "inspect the main pipe",
            "examine the main pipe",
            "look at the main pipe",
            "verify the main pipe",
            "check main pipe",
            "inspect main pipe",
            "survey the main pipe",
            "control the main pipe",
            "check the condition of the main pipe",
            "check the principal pipe",
            "inspect the principal pipe",
            "review the main pipe",
            "look over the main pipe",
            "scan the main pipe",
            "assess the main pipe",
        ],
        [
            "how is the main pipe doing? check",
            "give the main pipe an inspection",
            "I would like a look at the primary pipe",
            "main pipe: inspect it",
            "go over the main pipe carefully",
        ],
    ),
    "clear": (
        [
            "clear memory",
            "clear the memory",
            "reset the memory",
            "erase the memory",
            "wipe the memory",
            "forget everything",
            "delete the memory",
            "reset your memory",
            "clean the memory",
            "empty the memory",
            "clear your memory",
            "wipe your memory",
            "reset memory",
            "erase memory",
            "flush the memory",
            "clear all memory",
        ],
        [
            "start from a blank memory",
            "forget what you know so far",
            "memory wipe please",
            "get rid of everything stored in memory",
            "I want your memory cleared",
        ],
    ),
    "skip": (
        [
            "make me a coffee",
            "what is the weather today",
            "tell me a joke",
            "play some music",
            "order a pizza",
            "sing a song",
            "write a poem",
            "book a flight",
            "how old are you",
            "call my mother",
            "fly to the moon",
            "paint the boat red",
            "open the window",
            "print the report",
            "translate this text",
            "dance for me",
        ],
        [
            "could you do my taxes",
            "launch a rocket into orbit",
            "please bake a cake for the crew",
            "what is the capital of France",
            "recommend me a good movie",
        ],
    ),
}

CONFIRMS = ["yes", "yes, correct", "that's right", "exactly", "yes, go ahead", "correct", "confirmed"]
CORRECTIONS = ["no, I meant {c}", "no, {c}", "wrong, I want you to {c}", "not that, {c}", "I said {c}"]


@dataclass(frozen=True)
class Case:
    """One (request, memory) combination and its plan."""

    request: str
    plan: str
    memory: tuple[str, ...]  # context sentences the prompt must include
    context_dependent: bool


def _buoys(n: int) -> str:
    state = ("not found", "partial", "found")[n]
    return f"{n} of 2 yellow buoys: gate {state}."


def _cases() -> list[Case]:
    ring_ctx = ("Pipeline found.", "Damaged pipe found.", "Valve not closed.", "Ring untouched.")
    return [
        Case("waypoint", "acquire target, move to waypoint", ("Target not acquired.",), True),
        Case("waypoint", "move to waypoint", ("Target acquired.",), True),
        Case("gate", "find yellow buoy, find yellow buoy, pass through", (_buoys(0),), True),
        Case("gate", "find yellow buoy, pass through", (_buoys(1),), True),
        Case("gate", "pass through", (_buoys(2),), True),
        Case("gate_buoys", "find yellow buoy, find yellow buoy", (_buoys(0),), True),
        Case("gate_buoys", "find yellow buoy", (_buoys(1),), True),
        Case("survey", "survey", (), False),
        Case("map_area", "map area", ("Potential buoys detected in the buoy area.",), True),
        Case("map_area", "survey, map area", ("No potential buoys detected in the buoy area.",), True),
        Case("pipeline", "find given pipeline", (), False),
        Case("check_pipes", "check yellow pipe", ("Pipeline found.",), True),
        Case("check_pipes", "find given pipeline, check yellow pipe", ("Pipeline not found.",), True),
        Case("valve", "close valve", ("Pipeline found.", "Damaged pipe found.", "Valve not closed."), True),
        Case("valve", "find given pipeline, check yellow pipe, close valve", ("Pipeline not found.",), True),
        Case("ring", "catch ring", ring_ctx, True),
        Case("ring", "find given pipeline, check yellow pipe, catch ring", ("Pipeline not found.",), True),
        Case("ring_up", "catch ring, surface", ring_ctx, False),
        Case("surface", "surface", (), False),
        Case("main_pipe", "check main pipe", (), False),
        Case("clear", "clear memory", (), False),
        Case("skip", "skip", (), False),
    ]


CASES: tuple[Case, ...] = tuple(_cases())
_NOISE = {  # optional unrelated sentences, each only with requests naming its keyword
    "gate": ["Potential buoys detected in the buoy area.", "No potential buoys detected in the buoy area."],
    "gate_buoys": ["Potential buoys detected in the buoy area."],
    "map_area": [_buoys(0), _buoys(1), _buoys(2)],
    "main_pipe": ["Main pipe found.", "Main pipe not found.", "Pipeline found.", "Pipeline not found."],
    "waypoint": [],
}


def operations_line() -> str:
    """The constant operations line of every prompt."""
    return "Available operations: " + ", ".join(TAGS)


def make_prompt(command: str, memory: list[str], extra: list[str] | None = None) -> str:
    """A prompt in the mmframework layout."""
    context = " ".join(memory) if memory else "Nothing known yet."
    lines = [operations_line(), f"Current knowledge: {context}", f"Command: {command}", INSTRUCTION]
    return "\n".join(lines + (extra or []))


def _example(case: Case, phrases: list[str], rng: random.Random, clarification: bool, idx: int) -> TrainExample:
    memory = list(case.memory)
    noise = _NOISE.get(case.request, [])
    if noise and rng.random() < 0.4:
        memory.append(rng.choice(noise))
    rng.shuffle(memory)
    command = rng.choice(phrases)
    extra: list[str] = []
    if clarification:
        if rng.random() < 0.5:
            extra = [f"Previous response: {case.plan}", f"Clarification: {rng.choice(CONFIRMS)}"]
        else:
            other = rng.choice([c for c in CASES if c.request != case.request])
            vague = rng.choice(PHRASES[other.request][0])
            command = vague
            correction = rng.choice(CORRECTIONS).format(c=rng.choice(phrases))
            extra = [f"Previous response: {other.plan}", f"Clarification: {correction}"]
    kind = "clarification" if clarification else "classic"
    request = None if clarification else case.request
    return TrainExample(make_prompt(command, memory, extra), case.plan, f"b{CASES.index(case):02d}", kind, request)


def examples(per_case: int, *, hard: bool, seed: int, cases: tuple[Case, ...] = CASES) -> list[TrainExample]:
    """Examples of every case, 70/30 classic/clarification.

    Args:
        per_case: Examples per case (one case = one dataset batch).
        hard: Use the held-out unusual phrasings.
        seed: Random seed.
        cases: Which cases to generate.

    Returns:
        The examples, grouped by case.
    """
    rng = random.Random(seed)
    out: list[TrainExample] = []
    for case in cases:
        phrases = PHRASES[case.request][1 if hard else 0]
        n_clar = round(per_case * 0.3)
        for i in range(per_case):
            out.append(_example(case, phrases, rng, i < n_clar, i))
    return out


def reflection_examples(count: int, seed: int) -> list[TrainExample]:
    """Self-reflection prompts: ``1.0`` for the right plan, ``0.0`` for a wrong one."""
    rng = random.Random(seed)
    out: list[TrainExample] = []
    for i in range(count):
        case = rng.choice(CASES)
        base = _example(case, PHRASES[case.request][0], rng, False, i)
        right = i % 2 == 0
        plan = case.plan if right else rng.choice([c.plan for c in CASES if c.plan != case.plan])
        prompt = base.prompt + "\n" + REFLECTION.format(plan=plan)
        out.append(TrainExample(prompt, "1.0" if right else "0.0", "reflect" + ("1" if right else "0"), "reflection"))
    return out


def is_context_dependent(example: TrainExample) -> bool:
    """Whether the example's plan depends on the memory (by its batch id)."""
    if not example.batch_id.startswith("b"):
        return False
    return CASES[int(example.batch_id[1:])].context_dependent
