# yaml-language-server: $schema=../../../../schemas/vehicle.schema.json
vehicle:
  name: zeno_ros
  description: The Zeno AUV in a 2D simulator, with missions configured in missions.yaml (thesis section 6).
# The mission tags come from missions.yaml at every call (the extra_operations hook); each runs the
# behavior tree of its SIMM mission_tag. Only 'skip' is declared here.
operations_source: zeno_ros.missions
operations:
  - {tag: skip, description: does nothing; the request cannot be served}

# One tree per SIMM mission type (thesis 6.2). Each: start, the work, success; a failure anywhere falls
# through to 'mission failed', which logs "The mission failed." and keeps the tree failing.
behavior_trees:
  mission_failed:
    type: success_is_failure
    name: mission failed
    child: {type: behaviour, behaviour: zeno.report_failure, name: report failure}

  go_to_waypoint:
    type: selector
    children:
      - type: sequence
        name: reach the goal
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Goal mission started.}}
          - {type: behaviour, behaviour: zeno.goto, name: go to goal}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

  pass_through_gate:
    type: selector
    children:
      - type: sequence
        name: cross the gate
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Gate mission started.}}
          - {type: behaviour, behaviour: zeno.survey, name: search first gate buoy, params: {find: yellow, count: 1}}
          - {type: behaviour, behaviour: zeno.buoy_found, name: first gate buoy found,
             params: {find: yellow, count: 1, missing: Mission FAILED - gate buoy NOT found}}
          - {type: behaviour, behaviour: zeno.survey, name: search second gate buoy,
             params: {find: yellow, count: 2, center: found, radius: 4.0, spiral: true}}
          - {type: behaviour, behaviour: zeno.buoy_found, name: second gate buoy found,
             params: {find: yellow, count: 2, missing: Mission FAILED - second gate buoy NOT found}}
          - {type: behaviour, behaviour: zeno.pass_gate, params: {clearance: 1.0}}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

  survey:
    type: selector
    children:
      - type: sequence
        name: survey the area
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Survey mission started.}}
          - {type: behaviour, behaviour: zeno.survey}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

  find_buoy:
    type: selector
    children:
      - type: sequence
        name: find the buoy
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Find buoy mission started.}}
          - {type: behaviour, behaviour: zeno.survey, name: search buoy, params: {find: target}}
          - {type: behaviour, behaviour: zeno.buoy_found, params: {find: target}}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

  make_move:
    type: selector
    children:
      - type: sequence
        name: move around the buoy
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Move mission started.}}
          - type: selector
            name: locate buoy
            children:
              - {type: behaviour, behaviour: zeno.check_buoy_memory, params: {find: target}}
              - {type: subtree, subtree: search_target_buoy}
          - {type: behaviour, behaviour: zeno.move_around_buoy, params: {find: target, distance: 1.5}}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

  search_target_buoy:
    type: sequence
    name: find buoy
    children:
      - {type: behaviour, behaviour: zeno.survey, name: search buoy, params: {find: target}}
      - {type: behaviour, behaviour: zeno.buoy_found, params: {find: target}}

  map_area:
    type: selector
    children:
      - type: sequence
        name: map the area
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Map area mission started.}}
          - {type: behaviour, behaviour: zeno.survey}
          - {type: behaviour, behaviour: zeno.area_mapped}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

memory:
  - name: buoys_found
    type: list
    default: []
    render: "Buoys found so far: {{ value | join(', ') if value else 'none' }}"
    description: Colours of the buoys found so far (the mission objects).
  - name: completed_missions
    type: list
    default: []
    render: "Previous missions: {{ value | join(', ') if value else 'none' }}"
    description: Missions completed successfully so far.

# The thesis's field names (6.5, eq. 4 and 7): "Available missions", "Memory", "Mission '...' failed.",
# "Remaining missions were".
prompts:
  instruction: Generate a comma separated missions sequence from the available missions to satisfy the command
  clarification_instruction: >-
    Generate a comma separated missions sequence from the available missions to satisfy the command,
    paying attention to the clarification
  labels:
    operations: Available missions
    context: Memory
    task: Mission
    remaining: Remaining missions were

manager:
  completed_field: completed_missions

# The Zeno dataset of thesis 7.2: 17 output patterns (the tags of missions.yaml, with the 'make move A' and
# 'make move B' aliases standing for the three per-colour moves, plus skip), 100 training and 10 test
# examples each, 30% of them clarification prompts that confirm or correct. Besides the classic prompts,
# the plan-B batches hold the failure prompts of plan A (eq. 6, 7) and the "no" answers of the repeat
# prompt (6.5); the skip batch holds the "no" answers for missions that have no plan B.
#
# The memory rarely decides the plan here (thesis 7.2: "most of the time context is not used"), so the
# classic prompts are spread over the memory states a RAMI session goes through (&session_states in
# data/plans.yaml).
dataset:
  examples_per_batch: 100
  clarification_ratio: 0.3
  validation_fraction: 0.2
  test_fraction: 0.1
  self_reflection_per_batch: 20
  seed: 13
  confirmations:
    - yes, that is correct
    - confirmed
    - yes, go ahead
    - correct, send it
    - that's right
    - exactly, do it
    - affirmative
    - yes, that is the mission I meant
  command_corrections:
    - "no, I meant: {{ command }}"
    - "wrong, my request was: {{ command }}"
    - "that is not what I asked. {{ command }}"
    - "no, that is another mission. {{ command }}"

# The phrasings and batches of the dataset live beside this file, merged into `dataset` in order.
# The development sets choose models and thresholds; the test split judges them. hard_dev was written by
# helpers who saw neither the train nor the test variations (data/dev/brief_hard_dev.md) and is kept as
# written; hard_dev_ood is built from a blind writer's requests by `benchmarks/build_dev_sets.py`.
data:
  dataset: [data/requests.yaml, data/plans.yaml, data/phrasings.yaml]
  # Training phrasings of eight blind writers, one style each (data/phrasings/briefs/), filtered against every
  # held-out command by `benchmarks/build_phrasings.py`. None joins Zeno's dataset: with them (all groups, or the
  # refusals alone) the model planned fewer out-of-domain requests as missions but lost test or in-domain
  # development accuracy (Zeno's four goals and surveys differ by a compass word; docs/porting-guide.md).
  phrasings:
    file: data/phrasings.yaml
    sources: [data/phrasings/terse, data/phrasings/chatty, data/phrasings/indirect, data/phrasings/questions, data/phrasings/nonnative, data/phrasings/typos, data/phrasings/jargon, data/phrasings/polite]
    requests: []
  dev_sets:
    hard_dev:
      file: data/dev/hard_dev.jsonl
    hard_dev_ood:
      file: data/dev/hard_dev_ood.jsonl
      request: out_of_domain
      sources:
        - data/dev/ood/chitchat.txt
        - data/dev/ood/acknowledgements.txt
        - data/dev/ood/other_robots.txt
        - data/dev/ood/unsupported_tasks.txt
        - data/dev/ood/near_misses.txt
        - data/dev/ood/gibberish.txt
      seed: 26
  # The exam: blind-written like the development sets (data/exam/brief_*.md), built after them, evaluated once
  # at the end of a line of trials (`mmf evaluate VEHICLE --exam-set NAME`); nothing chooses on it.
  exam_sets:
    exam_in_domain:
      file: data/exam/in_domain.jsonl
      sources: [data/exam/in_domain]
      seed: 34
    exam_out_of_domain:
      file: data/exam/out_of_domain.jsonl
      request: out_of_domain
      sources:
        - data/exam/ood/near_other_action.txt
        - data/exam/ood/near_other_object.txt
        - data/exam/ood/near_capability.txt
        - data/exam/ood/other_robots.txt
        - data/exam/ood/state_questions.txt
        - data/exam/ood/chatter.txt
        - data/exam/ood/noise.txt
      seed: 34

# The thesis's schedule (batch 8 x 2, warm-up 50, linear decay, patience 3, threshold 0.05) on the
# embedded default (docs/training.md).
model:
  training:
    # 2 cheap frozen-encoder epochs, then 11 LoRA epochs (the LoRA epochs generalise to new phrasings), on
    # the training and validation examples together: data is what limits this model (docs/training.md, Refit).
    epochs: 13
    frozen_encoder_epochs: 2
    refit_with_validation: true
    group_by_length: true
  # No request slot: the pooled sentence embedding blurs the compass words Zeno's requests differ by, and
  # the model without it validates as well.
  backend_options: {request_slot: false}

# Words the lexical paraphraser may swap for the confidence variants. Directions, plan letters and colours
# are never swapped: they decide the mission.
# The thesis's CS rule, plus a novelty limit: a request less similar to every training command than all but
# 2% of the development sets' in-domain requests asks before it runs (`mmf train` fits it; docs/confidence.md).
confidence:
  novelty_limit: fitted
  synonyms:
    survey: [scan, sweep, explore]
    go to: [reach, head to, navigate to]
    map: [chart]
    perform: [do, carry out, execute]
    stop: [halt, abort]
    cross: [go through, traverse, pass through]
  fillers: [please, now, could you, right away]

