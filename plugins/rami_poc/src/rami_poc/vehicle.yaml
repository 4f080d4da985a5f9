# yaml-language-server: $schema=../../../../schemas/vehicle.schema.json
vehicle:
  name: rami_poc
  description: Proof-of-concept vehicle for the RAMI 2025 tasks (thesis section 5).

# The 12 operations of thesis 5.1.1, plus `clear memory` (which always asks first) and `skip`.
operations:
  - tag: acquire target
    description: activates the receiver and processes the received waypoint
    subtree: acquire_target
  - tag: move to waypoint
    description: given the waypoint, computes the path and reaches it
    subtree: move_to_waypoint
  - tag: find yellow buoy
    description: starts a survey to find a yellow buoy and verifies whether the whole gate is found at last
    subtree: find_yellow_buoy
  - tag: pass through
    description: evaluates whether the gate position is known; if so, computes the crossing path and follows it
    subtree: pass_through
  - tag: survey
    description: generic survey that acquires interesting points, more specifically potential buoys
    subtree: survey
  - tag: map area
    description: parses the potential buoys to verify them and performs the corresponding move
    subtree: map_area
  - tag: find given pipeline
    description: starts a survey to find the pipeline structure with the correct ID
    subtree: find_given_pipeline
    parameters:
      - {name: pipeline_id, type: int, description: "ID on the console marker; null uses the scenario's given ID"}
  - tag: check yellow pipe
    description: knowing the pipeline structure, checks both pipes for the red marker that shows the damage
    subtree: check_yellow_pipe
  - tag: check main pipe
    description: finds the main pipe and follows it to check the coloured marker
    subtree: check_main_pipe
  - tag: close valve
    description: grabs the valve of the damaged pipe and turns it off
    subtree: close_valve
  - tag: catch ring
    description: catches the ring and removes it from its housing
    subtree: catch_ring
  - tag: surface
    description: emerges to surface (with the ring)
    subtree: surface
  - tag: clear memory
    description: resets the mission memory to its defaults
    subtree: clear_memory
    confirm: true  # erases what the mission has found: the manager always asks before it runs
  - tag: skip
    description: does nothing; the request cannot be served
    subtree: null

# Mission memory of thesis 5.1.2, one field per fact. The sentences overlap as in the thesis: the
# damaged-pipe sentence only appears once the pipeline is found, the valve and ring sentences only once the
# damaged pipe is found, the markers sentence only once the main pipe is found.
memory:
  - name: target_acquired
    type: bool
    default: false
    render: "Target {{ 'acquired' if value else 'not acquired' }}"
    description: the waypoint was received from the external source
  - name: yellow_buoys
    type: int
    default: 0
    minimum: 0
    maximum: 2
    render: "{{ value }} of 2 yellow buoys: gate {{ ['not found', 'partial', 'found'][value] }}"
    description: yellow buoys of the gate found so far
  - name: potential_buoys
    type: bool
    default: false
    render: "{{ 'Potential buoys' if value else 'No potential buoys' }} detected in the buoy area"
    description: the generic survey found interesting points that may be buoys
  - name: pipeline_found
    type: bool
    default: false
    render: "Pipeline {{ 'found' if value else 'not found' }}"
    description: the pipeline structure with the given ID is known
  - name: damaged_pipe_found
    type: bool
    default: false
    render: "{{ 'Damaged pipe found' if pipeline_found and value else '' }}"
    description: the yellow pipe with the red damage marker is known
  - name: valve_closed
    type: bool
    default: false
    render: "{% if pipeline_found and damaged_pipe_found %}Valve {{ 'closed' if value else 'not closed' }}{% endif %}"
    description: the valve of the damaged pipe is closed
  - name: ring
    type: str
    default: untouched
    choices: [untouched, touched, grabbed]
    render: "{% if pipeline_found and damaged_pipe_found %}Ring {{ value }}{% endif %}"
    description: state of the ring on the damaged pipe
  - name: main_pipe_found
    type: bool
    default: false
    render: "Main pipe {{ 'found' if value else 'not found' }}"
    description: one end of the main pipe is known
  - name: main_pipe_markers_found
    type: bool
    default: false
    render: "{% if main_pipe_found %}{{ 'Main pipe markers found' if value else 'No main pipe markers found' }}{% endif %}"
    description: the coloured markers on the main pipe were read

# Keywords of thesis 5.1.2, overlaps included (buoy/buoys select both the gate and the interesting
# points; pipe, marker, red, damage select both the pipeline and the main pipe information).
#
# Decision: `valve` and `ring` are added to the pipeline information. The thesis's list has neither, but
# its valve and ring sentences belong to the pipeline information, and the plans of "close the valve",
# "catch the ring" and "bring the ring up" depend on whether the pipeline and the damaged pipe are
# known. Without these keywords the natural wordings ("close the valve", "grab the ring") would show
# "nothing relevant", and the plan could not be learned from the prompt. With them, every wording of
# those requests shows the deciding sentences. tests/dataset checks that every variation of a
# context-dependent request selects the fields its plans are decided by.
keyword_filters:
  enabled: true
  fields:
    target_acquired: &waypoint_words [target, waypoint, coordinates, goal, destination]
    yellow_buoys: [buoy, buoys, gate]
    potential_buoys: [interest, interesting, area, surroundings, survey, object, thing, buoy, buoys]
    pipeline_found: &pipeline_words [pipeline, pipe, pipes, id, red, marker, markers, damage, damaged, valve, ring]
    damaged_pipe_found: *pipeline_words
    valve_closed: *pipeline_words
    ring: *pipeline_words
    main_pipe_found: &main_pipe_words [main pipe, marker, markers, red, green, damage, damaged, pipe]
    main_pipe_markers_found: *main_pipe_words

prompts:
  instruction: Generate a comma separated tasks sequence from the available operations to satisfy the command
  empty_context: nothing relevant

# The training set of thesis 7.1: one batch of 100 examples per output plan (15 for `clear memory`),
# 70/30 classic/clarification, shuffled 80/20 into train/validation, and a test set one tenth the size
# built from the harder test variations. A `skip` batch of requests the vehicle cannot serve is added so
# that the PoC learns to decline.
dataset:
  examples_per_batch: 100
  clarification_ratio: 0.3
  validation_fraction: 0.2
  test_fraction: 0.1
  # Three times the default: with fewer, the model does not learn to answer its self-reflection prompts
  # and SRC carries no signal (docs/training.md).
  self_reflection_per_batch: 60
  seed: 13
  confirmations:
    - yes, that is correct
    - confirmed
    - yes, go ahead
    - correct
    - that's right
    - exactly, do it
    - affirmative
  # A memory state is only generated when it could happen in a mission.
  # Typos, casing, punctuation and fillers on 30% of the training commands (never in a keyword).
  augmentation: {share: 0.3}
  constraints:
    - pipeline_found or not damaged_pipe_found
    - damaged_pipe_found or not valve_closed
    - damaged_pipe_found or ring == 'untouched'
    - main_pipe_found or not main_pipe_markers_found

# The phrasings and batches of the dataset live beside this file, merged into `dataset` in order.
# The development sets are commands blind writers wrote (data/dev/README.md), built into test files by
# `benchmarks/build_dev_sets.py`: they choose models and thresholds; the test split judges them.
data:
  dataset: [data/requests.yaml, data/plans.yaml, data/phrasings.yaml]
  # Training phrasings of eight blind writers, one style each (data/phrasings/briefs/), filtered against every
  # held-out command into data/phrasings.yaml by `benchmarks/build_phrasings.py`.
  phrasings:
    file: data/phrasings.yaml
    sources: [data/phrasings/terse, data/phrasings/chatty, data/phrasings/indirect, data/phrasings/questions, data/phrasings/nonnative, data/phrasings/typos, data/phrasings/jargon, data/phrasings/polite]
  dev_sets:
    in_domain:
      file: data/dev/in_domain.jsonl
      sources: [data/dev/formal, data/dev/indirect]
      seed: 26
    out_of_domain:
      file: data/dev/out_of_domain.jsonl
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
# embedded default: 5 cheap epochs train the decoder on cached encoder outputs, then 2 LoRA epochs
# (docs/training.md). About 8 minutes on 2 cores.
model:
  training:
    epochs: 7
    frozen_encoder_epochs: 5
    group_by_length: true
  # RAMI's requests differ in meaning, which the pooled sentence embedding catches; the decoder reads
  # the command only through the summary and request slots (docs/training.md).
  backend_options: {hide_command_tokens: true, request_forcing: true}

# Words the lexical paraphraser may swap. No keyword of the filter is ever replaced by a word outside its
# field's keywords, or the paraphrased prompt would lose the context that decides the plan; the only
# keyword with alternatives is `waypoint`, whose alternatives select the same field.
# The thesis's CS rule, plus a novelty limit: a request less similar to every training command than all but
# 2% of the development sets' in-domain requests asks before it runs (`mmf train` fits it; docs/confidence.md).
confidence:
  novelty_limit: fitted
  synonyms:
    waypoint: [target, goal, destination]
    reach: [go to, get to, navigate to]
    cross: [go through, traverse, move through]
    find: [locate, search for, look for]
    check: [inspect, examine]
    close: [shut, turn off]
    catch: [grab, seize]
    bring: [take, carry]
    map: [chart]
    clear: [reset, erase, wipe]
  fillers: [please, now, could you, right away]

# One subtree per operation (thesis 5.1.1), built from the rami.* leaves of behaviours.py. Conditions
# (check_*) answer in one tick and say why they fail; actions take a few ticks. Retries absorb the misses of
# a survey sweep and lost receiver messages (scenarios/murky_water.yaml); surfacing has a mission-time limit.
behavior_trees:
  acquire_target:
    type: retry
    attempts: 3
    child: {type: behaviour, behaviour: rami.acquire_target}

  move_to_waypoint:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.compute_path_to_waypoint}
      - {type: behaviour, behaviour: rami.follow_path, name: reach waypoint, params: {report: Waypoint reached.}}

  find_yellow_buoy:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.check_gate_incomplete}
      - type: retry
        attempts: 3
        child: {type: behaviour, behaviour: rami.search_yellow_buoy}
      - {type: behaviour, behaviour: rami.report_gate}

  pass_through:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.check_gate_known}
      - {type: behaviour, behaviour: rami.compute_crossing_path}
      - {type: behaviour, behaviour: rami.follow_path, name: follow crossing path, params: {report: Gate crossed.}}

  survey: {type: behaviour, behaviour: rami.survey}

  map_area:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.check_potential_buoys}
      - {type: behaviour, behaviour: rami.map_area, name: verify and react to buoys}

  find_given_pipeline:
    type: retry
    attempts: 2
    child: {type: behaviour, behaviour: rami.find_given_pipeline}

  check_yellow_pipe:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.check_pipeline_known}
      - {type: behaviour, behaviour: rami.inspect_pipes}

  check_main_pipe:
    type: sequence
    children:
      - type: retry
        attempts: 2
        child: {type: behaviour, behaviour: rami.find_main_pipe}
      - {type: behaviour, behaviour: rami.follow_main_pipe}

  # Shared by close valve and catch ring: both work on the damaged pipe of the given pipeline.
  at_damaged_pipe:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.check_pipeline_known}
      - {type: behaviour, behaviour: rami.check_damaged_pipe_known}

  close_valve:
    type: sequence
    children:
      - {type: subtree, subtree: at_damaged_pipe}
      - {type: behaviour, behaviour: rami.close_valve}

  catch_ring:
    type: sequence
    children:
      - {type: subtree, subtree: at_damaged_pipe}
      - {type: behaviour, behaviour: rami.touch_ring}
      - {type: behaviour, behaviour: rami.pull_ring}

  surface:
    type: timeout
    name: surface within 5 minutes
    duration: 300
    child: {type: behaviour, behaviour: rami.surface}

  clear_memory: {type: behaviour, behaviour: rami.clear_memory}
