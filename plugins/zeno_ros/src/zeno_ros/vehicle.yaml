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
# classic prompts are spread over the memory states a RAMI session goes through (&session_states).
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
  requests:
    survey_ne:
      train:
        - survey the NE quadrant
        - survey the north-east quadrant
        - survey the northeast quadrant
        - do a survey of the NE quadrant
        - scan the north-east quadrant
        - explore the northeast quadrant
        - sweep the NE quadrant
        - survey the north east area
        - perform a lawnmower survey of the northeast
        - map the NE quadrant
        - run a survey over the north-east sector
        - inspect the whole northeast quadrant
        - cover the NE quadrant with a survey
        - search the north-east quadrant
        - survey the top right quadrant
        - look around the northeast quadrant
        - "survey the NE sector"
        - "survey the northeast quarter"
        - "lawnmower survey of the NE quadrant"
        - "scan the upper right quadrant"
        - "I need a full survey of the north-east quadrant"
        - "could you survey the north east quadrant"
        - "the next thing is a survey of the northeast zone"
        - "survey request: NE quadrant, lawnmower pattern"
        - "sweep the whole north-east area with a lawnmower pattern"
        - "explore the top right sector"
        - "run a lawnmower over the northeast region"
        - "cover the entire north east quarter"
        - "do a sweep of the upper right part of the map"
        - "search the whole NE zone"
        - "I want the northeast part of the field surveyed"
        - "we have not looked at the north-east yet, so please run a lawnmower survey over that whole quadrant"
        - "survey the NE region"
        - "scan the entire northeast sector"
        - "examine the whole north east zone"
        - "perform a survey in the north-east part of the map"
        - "go survey the northeast"
        - "please sweep the NE area back and forth"
        - "survey the upper-right quadrant of the field"
        - "start surveying the north-east quadrant"
        # added in the third session, written without sight of the test variations
        - "lawnmower the whole north-eastern quadrant"
        - "run back-and-forth survey lines across the NE quarter of the field"
        - "survey the entire quadrant where the gate is, but do not cross the gate"
        - "cover every part of the top-right quarter, not just its centre"
        - "I don't want you to just sit at the NE goal, survey that entire quadrant"
        - "systematic coverage of the north-east subarea please"
        - "pls survey NE quad"
        - "NE survey"
        - "now that the gate is behind us, go back and sweep the complete north-eastern sector"
        - "do transects over the upper right portion of the map"
        - "survey the right-hand top corner of the field, the full quadrant"
        - "would you mind running a survey of the northeastern quadrant?"
        - "survey the quadrant just north of the south-east one"
        - "cover the quadrant east of the north-west one with a lawnmower pattern"
        - "sweep the whole quarter diagonally opposite the buoy field"
        - "survey the gate quadrant from end to end without going through the gate"
        - "go up to the northeast and comb the whole quadrant"
        - "full coverage survey, north east part of the field"
        - "I'd like a complete lawnmower pass over the NE subarea"
        - "scan every metre of the north-east quadrant"
        - "survey the far top-right zone"
        - "run the NE quadrant survey mission"
        - "can u do a sweep over north east quarter, the whole thing"
        - "search the entire upper-right section of the map in parallel lines"
        - "explore the full NE portion of the map with a lawnmower"
        - "give the north-eastern part of the field a thorough survey"
        - "survey the top right of the map"
        - "do a systematic sweep of the quadrant in the upper right corner"
        - "don't just go to the centre of the north-east quadrant, cover the whole area"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "The next task on the mission plan is a complete lawnmower survey of the north-east quadrant, covering it edge to edge."
        - "Mission briefing: Zeno is to perform systematic parallel-track coverage of the entire northeastern subarea of the field."
        - "We still need survey data for the upper right quarter, so please cover all of it."
        - "It would help if you ran a full back-and-forth sweep of the NE quadrant so we know what is down there."
        - "survey the quadrant that holds the two yellow gate buoys, the whole area rather than passing the gate"
        - "the quarter to the right of NW is the one to survey, all of it"
        - "cover the part of the field diagonally across from the south-west quadrant with survey lines"
        - "Not the NE goal point, the entire NE quadrant, lawnmower style."
        - "ne quad lawnmower go"
        - "survy the north east quadrent completly"
        - "Our chart of the north-eastern quarter is empty, fill it in by surveying that quadrant end to end."
        - "grid search the NE square"
        - "survey the NE quarter, don't just park at its middle"
        - "The gate quadrant needs a full area survey, so cover the north-east with parallel lanes and leave the gate passage for later."
        - "I'm not asking you to go to the north-east centre, I'm asking for a survey of the entire quadrant."
        - "could Zeno carry out a back and forth survey of the quadrant in the top right of the map?"
        - "NE sector full-area sweep"
        - "survey the quadrant north of SE and east of NW"
        - "it would be good to have the north east quarter surveyed in full before we end the run"
        - "do a complete pass over the quadrant up and to the right of the map centre"
        - "Once we are done here, the vehicle should work its way across the whole top-right region in evenly spaced legs."
        - "Requesting area coverage, northeast quadrant, standard lawnmower spacing."
        - "To find out whether anything else is near the gate, survey that entire north-east quarter."
        - "lawnmower NE, all of it"
        - "upper rt quadrant survey pls"
        - "survey northeast quad now no goal"
        - "Task for Zeno: methodically scan the quadrant in the upper right, traversing it in parallel rows until nothing is left."
        - "the remaining job is to cover the NE quarter with a survey pattern"
        - "survey the eastern half's northern quadrant completely"
        - "You don't need to stop in the middle of the north-east, just sweep the whole quadrant."
        - "sweep north-east, full quadrant, back and forth"
        - "Honestly the best use of the remaining time is a lawnmower over the whole top-right quadrant."
        - "cover NE"
        - "Begin a lawnmower survey of the NE quadrant and keep going until the entire quarter has been covered."
        - "the upper right corner of the map still needs to be surveyed, the whole quarter please"
        - "do the survey in the north east, not the goal, the area"
        - "run survey lanes through the north-east quarter, the one containing the gate"
        - "can you comb the northeastern part of the field in lanes"
        - "Let's get survey coverage of the NE: lawnmower over the entire quadrant, edges included."
        - "survey the north-eastern quarter so we have a picture of the whole area"
      test:
        - "I'd like a complete lawnmower coverage of the sector lying north and east of the map centre"
        - sweep back and forth over the entire upper right portion of the field and report what you see
        - "the north-east quadrant has not been covered yet, run the survey pattern across all of it"
        - "go over every metre of the NE sector, not just its centre"
        - conduct an area survey in the quadrant where the gate is supposed to be
        - explore the north eastern part of the competition area systematically
        - systematic coverage is needed in the top-right quarter of the map
        - scan the northeast subarea from edge to edge with the sonar on
        - "survey request: quadrant NE, complete coverage"
        - could you inspect the full north-east quarter of the field for anything of interest
    survey_nw:
      train:
        - survey the NW quadrant
        - survey the north-west quadrant
        - survey the northwest quadrant
        - do a survey of the NW quadrant
        - scan the north-west quadrant
        - explore the northwest quadrant
        - sweep the NW quadrant
        - survey the north west area
        - perform a lawnmower survey of the northwest
        - map the NW quadrant
        - run a survey over the north-west sector
        - inspect the whole northwest quadrant
        - cover the NW quadrant with a survey
        - search the north-west quadrant
        - survey the top left quadrant
        - look around the northwest quadrant
        - "survey the NW sector"
        - "survey the northwest quarter"
        - "lawnmower survey of the NW quadrant"
        - "scan the upper left quadrant"
        - "I need a full survey of the north-west quadrant"
        - "could you survey the north west quadrant"
        - "the next thing is a survey of the northwest zone"
        - "survey request: NW quadrant, lawnmower pattern"
        - "sweep the whole north-west area with a lawnmower pattern"
        - "explore the top left sector"
        - "run a lawnmower over the northwest region"
        - "cover the entire north west quarter"
        - "do a sweep of the upper left part of the map"
        - "search the whole NW zone"
        - "I want the northwest part of the field surveyed"
        - "we have not looked at the north-west yet, so please run a lawnmower survey over that whole quadrant"
        - "survey the NW region"
        - "scan the entire northwest sector"
        - "examine the whole north west zone"
        - "perform a survey in the north-west part of the map"
        - "go survey the northwest"
        - "please sweep the NW area back and forth"
        - "survey the upper-left quadrant of the field"
        - "start surveying the north-west quadrant"
        # added in the third session, written without sight of the test variations
        - "lawnmower the entire north-western quadrant"
        - "lay parallel survey tracks across the NW quarter"
        - "survey the quadrant directly north of the buoy field"
        - "cover every bit of the top-left quarter, not only its middle"
        - "no need to stop at the NW goal, I want the whole quadrant surveyed"
        - "complete area coverage of the north-west subarea"
        - "survey NW quad pls"
        - "NW sweep"
        - "the central survey is finished, so next comb the entire north-western sector"
        - "run transects across the upper left portion of the map"
        - "survey the left-hand top corner of the field, every part of that quadrant"
        - "would it be possible to survey the northwestern quadrant for me?"
        - "survey the quadrant to the west of the gate"
        - "cover the quadrant above the south-west one with a lawnmower"
        - "sweep the whole quarter diagonally across from the south-east quadrant"
        - "survey the quadrant on the left of the one with the gate, all of it"
        - "head up to the northwest and search through the whole quadrant"
        - "systematic survey, north west part of the field"
        - "one full lawnmower pass over the NW subarea, please"
        - "scan every corner of the north-west quadrant"
        - "survey the far upper-left zone of the field"
        - "kick off a lawnmower over the NW, please"
        - "cover the north west quarter with a sweep, whole of it"
        - "search the whole upper-left section of the map line by line"
        - "nobody has covered the north-west yet; survey all of it rather than just its centre"
        - "explore the full NW part of the map using the lawnmower pattern"
        - "i want the northwestern zone swept completely"
        - "survey the top left of the map"
        - "perform a systematic sweep of the top-left corner quadrant"
        - "survey the NW, every part of it, not just the goal point"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "For the coming leg, program Zeno to cover the north-western quadrant with a lawnmower pattern from its western edge to the map centre line."
        - "Operations note: a full area survey of the NW subarea is required for today's dive."
        - "What remains outstanding is the top-left quarter; we need it swept completely."
        - "It would be really useful to know what is in the upper left, so please run a lawnmower across that whole quadrant."
        - "survey the quarter west of the north-east one, all of it"
        - "the quadrant sitting on top of the SW one needs lawnmower coverage end to end"
        - "survey whichever quadrant is diagonal to SE, every bit of it"
        - "The quadrant bordering the NE on its west side and the SW on its north side needs a complete survey."
        - "Forget about the NW goal point; I need the whole north-west quarter surveyed."
        - "nw lawnmower asap"
        - "servey the nortwest quadrant fully"
        - "full cover NW quad"
        - "kick off area coverage of NW"
        - "Please set up a survey that systematically crosses the entire upper-left region of the map in straight legs."
        - "We have zero coverage of the top left so far; run a survey over that entire quadrant."
        - "The next step is a sweep of the northwest quarter, from boundary to boundary."
        - "lawn mower pattern over north west quarter"
        - "Leave no lane of the upper-left quarter unsurveyed."
        - "back and forth across the NW square until finished"
        - "Top-left quadrant, full survey, go."
        - "survey the northwest but don't stop at the centre point of it"
        - "Because the north-west looked interesting on the chart, cover that quadrant fully with a lawnmower survey."
        - "Zeno should now be assigned the northwestern portion of the field for a full coverage run."
        - "I'm not after a trip to the NW goal, I'm after a survey of that entire quadrant."
        - "survey the upper quadrant on the left-hand side of the map"
        - "queued: north-west quadrant coverage run"
        - "rake the whole top-left quarter with parallel lines"
        - "survey northwest plz entire quad"
        - "any chance you could lawnmower the top-left corner quadrant for us?"
        - "Nobody should be able to say we skipped part of the north-west, so survey the whole quarter."
        - "Move to the northern quadrant on the western side of the centre and survey the whole of it."
        - "survey the quadrant left of NE"
        - "let's get the north west quarter fully surveyed while we still have battery"
        - "Survey the north-west, the complete quadrant, not just the point at its middle."
        - "NW area search, parallel lanes"
        - "head northwest and work through the whole quarter in strips"
        - "we've done the other corners, the upper left one still needs its lawnmower survey"
        - "i need data on the entire northwest area, sweep it"
        - "The north-western sector should be surveyed in its entirety, with tracks spaced evenly across it."
        - "pls do the nw survey, whole quadrant not just the middle"
      test:
        - "I'd like a complete lawnmower coverage of the sector lying north and west of the map centre"
        - sweep back and forth over the entire upper left portion of the field and report what you see
        - "the north-west quadrant has not been covered yet, run the survey pattern across all of it"
        - "go over every metre of the NW sector, not just its centre"
        - conduct an area survey in the quadrant opposite to the buoy field on the north side
        - explore the north western part of the competition area systematically
        - systematic coverage is needed in the top-left quarter of the map
        - scan the northwest subarea from edge to edge with the sonar on
        - "survey request: quadrant NW, complete coverage"
        - could you inspect the full north-west quarter of the field for anything of interest
    survey_se:
      train:
        - survey the SE quadrant
        - survey the south-east quadrant
        - survey the southeast quadrant
        - do a survey of the SE quadrant
        - scan the south-east quadrant
        - explore the southeast quadrant
        - sweep the SE quadrant
        - survey the south east area
        - perform a lawnmower survey of the southeast
        - map the SE quadrant
        - run a survey over the south-east sector
        - inspect the whole southeast quadrant
        - cover the SE quadrant with a survey
        - search the south-east quadrant
        - survey the bottom right quadrant
        - look around the southeast quadrant
        - "survey the SE sector"
        - "survey the southeast quarter"
        - "lawnmower survey of the SE quadrant"
        - "scan the lower right quadrant"
        - "I need a full survey of the south-east quadrant"
        - "could you survey the south east quadrant"
        - "the next thing is a survey of the southeast zone"
        - "survey request: SE quadrant, lawnmower pattern"
        - "sweep the whole south-east area with a lawnmower pattern"
        - "explore the bottom right sector"
        - "run a lawnmower over the southeast region"
        - "cover the entire south east quarter"
        - "do a sweep of the lower right part of the map"
        - "search the whole SE zone"
        - "I want the southeast part of the field surveyed"
        - "we have not looked at the south-east yet, so please run a lawnmower survey over that whole quadrant"
        - "survey the SE region"
        - "scan the entire southeast sector"
        - "examine the whole south east zone"
        - "perform a survey in the south-east part of the map"
        - "go survey the southeast"
        - "please sweep the SE area back and forth"
        - "survey the lower-right quadrant of the field"
        - "start surveying the south-east quadrant"
        # added in the third session, written without sight of the test variations
        - "lawnmower the whole south-eastern quadrant"
        - "go back and forth over the SE quarter until it is all covered"
        - "survey the quadrant right below the gate quadrant"
        - "cover the whole bottom-right quarter, not just the middle point"
        - "no goal this time: survey the entire south-east quadrant"
        - "systematic area coverage of the south-east subarea"
        - "survey SE quad asap"
        - "SE survey please"
        - "we finished the north-west, so next sweep all of the south-eastern sector"
        - "do survey transects over the lower right part of the map"
        - "survey the right-hand bottom corner of the field, the complete quadrant"
        - "could you kindly perform a survey of the southeastern quadrant?"
        - "survey the quadrant east of the buoy field"
        - "cover the quadrant diagonally opposite the north-west one with a lawnmower"
        - "sweep the whole quarter to the right of the south-west quadrant"
        - "survey everything in the quadrant south of the gate, but leave the gate alone"
        - "go down to the southeast and comb through the whole quadrant"
        - "complete coverage of the south east part of the field"
        - "I'd like one full lawnmower pass over the SE subarea"
        - "scan every square metre of the south-east quadrant"
        - "survey the far bottom-right zone"
        - "start the SE quadrant survey mission"
        - "do a sweep on south east quarter, all of it"
        - "search the entire lower-right section of the map in parallel tracks"
        - "the south-east still needs covering; survey the full quadrant, not only its centre"
        - "explore the full SE portion of the map with a lawnmower"
        - "give the south-eastern part of the field a full survey"
        - "survey the bottom right of the map"
        - "do a systematic sweep of the quadrant in the lower right corner"
        - "rather than going to the south-east goal, survey that whole quadrant"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "Zeno, your next assignment is a comprehensive survey of the south-eastern quadrant, running lawnmower lines until the whole area is done."
        - "Tasking: coverage survey, lower-right quarter, parallel legs, complete area."
        - "There is still a hole in our data for the bottom right, so could you survey the full quadrant?"
        - "A back-and-forth sweep of the SE quadrant would tell us what the area contains, please carry one out."
        - "the quadrant below the north-east one needs surveying from end to end"
        - "go east of the SW quadrant and lawnmower the neighbouring quarter completely"
        - "NW's diagonal counterpart quadrant needs a full survey"
        - "survey the quarter that has NE above it and SW to its left, the whole thing"
        - "skip the south-east goal point, I want the full quadrant swept"
        - "se mow go"
        - "survey the south est quadrant all of it"
        - "SE coverage run"
        - "sweep SE quad"
        - "The vehicle should lay a lawnmower pattern over the whole lower-right part of the map, please."
        - "Nothing has been recorded in the south-eastern quarter yet, so survey it from one side to the other."
        - "What's needed now is coverage of the entire bottom-right square, not a visit to one point."
        - "Plot a zigzag survey through the complete south east sector and run it."
        - "zig zag over the lower right quadrant till done"
        - "SE quarter survey, the whole area, don't hold at the goal"
        - "With the northern half finished, move down and sweep the whole south-eastern quadrant in lanes."
        - "Direct Zeno to conduct an area coverage survey of the southeastern region, edge to edge."
        - "we want to see the whole southeast so survey all of it then come back"
        - "a transit to the SE centre is not what I want; survey the quadrant in its entirety"
        - "survey the right-hand quadrant of the bottom half"
        - "next item on the list: SE quadrant coverage survey"
        - "comb the bottom-right quarter strip by strip"
        - "Is it possible for the vehicle to run survey legs over the whole bottom-right quadrant?"
        - "The crew wants the south-east quarter swept completely so that nothing in it gets missed."
        - "Go south-east of the map centre and cover that entire quarter with a survey."
        - "before we recover the vehicle, the south-east quarter should get a full survey"
        - "run lawnmower tracks across the SE, right up to its borders"
        - "survey everything below and right of the map centre"
        - "south-east survey, plain lawnmower, whole quadrant"
        - "I want a plain area survey of the whole SE quadrant, we're not looking for buoys this time"
        - "the bottom right corner quarter is next, survey every part of it"
        - "survay SE quadrant pleese"
        - "run the lawnmower in the south east till the whole quarter is covered"
        - "To check the seabed in the lower right, survey that entire quadrant in parallel lines."
        - "Close out the day by surveying every bit of the southeastern quarter."
        - "SE: whole-quadrant survey, not the goal"
      test:
        - "I'd like a complete lawnmower coverage of the sector lying south and east of the map centre"
        - sweep back and forth over the entire lower right portion of the field and report what you see
        - "the south-east quadrant has not been covered yet, run the survey pattern across all of it"
        - "go over every metre of the SE sector, not just its centre"
        - conduct an area survey in the quadrant below the gate
        - explore the south eastern part of the competition area systematically
        - systematic coverage is needed in the bottom-right quarter of the map
        - scan the southeast subarea from edge to edge with the sonar on
        - "survey request: quadrant SE, complete coverage"
        - could you inspect the full south-east quarter of the field for anything of interest
    survey_sw:
      train:
        - survey the SW quadrant
        - survey the south-west quadrant
        - survey the southwest quadrant
        - do a survey of the SW quadrant
        - scan the south-west quadrant
        - explore the southwest quadrant
        - sweep the SW quadrant
        - survey the south west area
        - perform a lawnmower survey of the southwest
        - map the SW quadrant
        - run a survey over the south-west sector
        - inspect the whole southwest quadrant
        - cover the SW quadrant with a survey
        - search the south-west quadrant
        - survey the bottom left quadrant
        - look around the southwest quadrant
        - "survey the SW sector"
        - "survey the southwest quarter"
        - "lawnmower survey of the SW quadrant"
        - "scan the lower left quadrant"
        - "I need a full survey of the south-west quadrant"
        - "could you survey the south west quadrant"
        - "the next thing is a survey of the southwest zone"
        - "survey request: SW quadrant, lawnmower pattern"
        - "sweep the whole south-west area with a lawnmower pattern"
        - "explore the bottom left sector"
        - "run a lawnmower over the southwest region"
        - "cover the entire south west quarter"
        - "do a sweep of the lower left part of the map"
        - "search the whole SW zone"
        - "I want the southwest part of the field surveyed"
        - "we have not looked at the south-west yet, so please run a lawnmower survey over that whole quadrant"
        - "survey the SW region"
        - "scan the entire southwest sector"
        - "examine the whole south west zone"
        - "perform a survey in the south-west part of the map"
        - "go survey the southwest"
        - "please sweep the SW area back and forth"
        - "survey the lower-left quadrant of the field"
        - "start surveying the south-west quadrant"
        # added in the third session, written without sight of the test variations
        - "lawnmower the whole south-western quadrant"
        - "run back-and-forth lines over the SW quarter of the field"
        - "survey the entire quadrant that contains the buoy field, as a plain lawnmower survey, not a buoy mapping"
        - "cover the whole bottom-left quarter, not only its centre"
        - "don't stop at the SW goal, survey that quadrant completely"
        - "systematic coverage of the south-west subarea, please"
        - "pls survey SW quad"
        - "SW survey"
        - "since the north-east is done, now sweep the complete south-western sector"
        - "do transects over the lower left portion of the map"
        - "survey the left-hand bottom corner of the field, all of the quadrant"
        - "would it be possible to survey the southwestern quadrant?"
        - "survey the quadrant diagonally opposite the gate"
        - "cover the quadrant south of the north-west one with a lawnmower pattern"
        - "sweep the whole quarter to the west of the south-east quadrant"
        - "survey the quadrant below the top-left one, end to end"
        - "head down to the southwest and comb the whole quadrant"
        - "full area survey of the south west part of the field"
        - "I'd like a complete lawnmower pass over the SW subarea"
        - "scan every part of the south-west quadrant"
        - "survey the far bottom-left zone"
        - "run the SW quadrant survey mission"
        - "can u do a sweep over the south west quarter, whole of it"
        - "search the entire lower-left section of the map in parallel tracks"
        - "the south-west hasn't been covered yet; survey all of it, not just the centre point"
        - "explore the full SW portion of the map with a lawnmower"
        - "give the south-western part of the field a thorough survey"
        - "survey the bottom left of the map"
        - "do a systematic sweep of the quadrant in the lower left corner"
        - "cover the whole southwest quarter, not only its centre"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "The final item in this mission is a full-coverage lawnmower survey of the south-western quadrant, every lane from the edge to the centre line."
        - "Mission plan, step four: systematic area survey of the bottom-left quarter of the field."
        - "The lower left of the field is all that's left unsurveyed; could the vehicle cover that whole quadrant?"
        - "If possible, sweep the whole SW quadrant; we want to understand that area as a whole."
        - "move one quadrant down from the north-west and survey that whole quarter"
        - "survey the neighbour of SE on its western side, the whole quadrant"
        - "Survey the quadrant diagonally across from the north-east, the whole of it."
        - "survey the quadrant bounded by NW to the north and SE to the east"
        - "I don't need the SW goal point, I need the SW quadrant surveyed completely."
        - "sw lawnmower start"
        - "survey the south wesst quadrant complete"
        - "SW quad coverage pls"
        - "sw sweep full"
        - "Run a plain lawnmower survey over the whole lower-left region; this is general coverage, not a buoy mapping job."
        - "Survey the south-western quarter completely so we can compare it with the other three."
        - "Next we need the bottom-left square filled in with survey lines, every part of it."
        - "I'd like a serpentine survey path run across the entire south west sector."
        - "surveyy SW plz whole quarter"
        - "Lower-left quarter: survey, full area, lawnmower."
        - "sweep the southwest but not just the middle point, the full quadrant"
        - "Once you are back from the north, cover the south-western quadrant in full with lawnmower legs."
        - "Have the vehicle survey the southwestern part of the map completely before it surfaces."
        - "let's see what's in the southwest, survey the entire quadrant"
        - "Sitting at the south-west centre won't do, we want the quadrant covered top to bottom."
        - "survey the western of the two southern quadrants"
        - "pending job: south-west quadrant area survey"
        - "plough through the lower-left quarter lane after lane"
        - "would you be so kind as to survey the bottom-left corner quadrant in full?"
        - "for the site report we need the complete south-west quarter surveyed"
        - "From the map centre, head towards the lower left and survey that complete quarter."
        - "SW of centre, survey that quadrant all over"
        - "south west quarter fully surveyed please, thats the priority now"
        - "SW: general area sweep, edges too"
        - "cover all of the southwestern quarter with parallel survey tracks"
        - "comb the lower left corner quarter thoroughly"
        - "lawnmower sw quadrant, entire"
        - "Please lay evenly spaced transects over the entire south-western sector."
        - "the SW whole quadrant survey please (no goal point)"
        - "A comprehensive survey of the bottom-left quadrant is required, please do it with a lawnmower pattern."
        - "go to the southwest and work back and forth over the entire quadrant"
      test:
        - "I'd like a complete lawnmower coverage of the sector lying south and west of the map centre"
        - sweep back and forth over the entire lower left portion of the field and report what you see
        - "the south-west quadrant has not been covered yet, run the survey pattern across all of it"
        - "go over every metre of the SW sector, not just its centre"
        - conduct a plain area survey of the south western quadrant without any buoy reaction
        - explore the south western part of the competition area systematically
        - systematic coverage is needed in the bottom-left quarter of the map
        - scan the southwest subarea from edge to edge with the sonar on
        - "survey request: quadrant SW, complete coverage"
        - could you inspect the full south-west quarter of the field for anything of interest
    survey_center:
      train:
        - survey the center
        - do a central survey
        - survey the centre of the map
        - perform a central survey
        - scan the middle of the area
        - explore the center of the field
        - spiral survey from the center
        - survey the middle of the map
        - run a survey around the center
        - sweep the central area
        - inspect the center of the area
        - do a spiral around the map center
        - survey the central zone
        - search the middle of the field
        - cover the center with a spiral
        - look around the center of the map
        - "survey the centre"
        - "spiral survey around the middle of the map"
        - "do a spiral survey at the map centre"
        - "scan the central part of the field"
        - "I need a central survey"
        - "could you survey the middle of the field"
        - "the next thing is a spiral survey from the centre of the map"
        - "survey request: central, spiral pattern"
        - "explore the central region"
        - "sweep the middle of the map with a spiral"
        - "run the central survey"
        - "start a spiral from the map center and survey outward"
        - "search around the centre of the field"
        - "cover the central sector"
        - "survey the heart of the map"
        - "we have not checked the middle yet, so start a spiral survey from the centre of the map"
        - "inspect the middle zone with a spiral pattern"
        - "do a survey of the central area"
        - "scan around the middle point of the map"
        - "carry out the central spiral survey"
        - "spiral around the center"
        - "survey the middle part of the field"
        - "look over the central region of the map"
        - "begin a center survey"
        # added in the third session, written without sight of the test variations
        - "spiral out from the middle of the field"
        - "survey the centre of the whole map with a spiral pattern"
        - "cover the central zone where all four quadrants meet"
        - "do the spiral survey in the middle, not any of the quadrants"
        - "survey the area around the starting point in the middle of the field"
        - "centre survey pls"
        - "central spiral"
        - "now that the quadrants are covered, spiral around the middle of the map"
        - "scan the core of the field with an outward spiral"
        - "survey the middle region between the gate and the buoy field"
        - "could you please carry out a spiral survey of the map centre?"
        - "sweep the centre point of the field in a spiral"
        - "survey the central part of the map, spiralling outwards"
        - "I want the middle of the field checked with a spiral"
        - "explore the centre of the safe area"
        - "do a spiral sweep around the midpoint of the map"
        - "do the spiral one in the centre of the field"
        - "survey the centre, not a corner"
        - "cover the central portion of the area with a spiral pattern"
        - "inspect the area at the very centre of the field"
        - "start at the middle of the map and spiral outwards to survey it"
        - "survey the centre of the field where the four subareas touch"
        - "spiral search in the centre of the operating area"
        - "the middle hasn't been surveyed, go spiral around it"
        - "scan the centre zone of the map with a spiral"
        - "do a survey around the center point of the whole field"
        - "examine the central area, spiral pattern please"
        - "center survey now"
        - "explore around the middle of the area with the spiral survey"
        - "survey the central sector of the map, spiral from the centre"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "for the next leg, begin at the point where the four quadrants meet and run an expanding spiral survey outward"
        - "the middle of the operating field is still unmapped, so survey it with a spiral starting at the centre point"
        - "we still need the central survey done before the vehicle returns"
        - "it would help if Zeno spiralled outwards from the map centre so we know what lies in the middle"
        - "next task is the centre spiral, not any single quadrant"
        - "start at the junction of NE NW SE and SW and survey in a widening spiral"
        - "rather than visiting one quadrant, spiral survey the area around the middle of the field"
        - "please execute the spiral survey pattern centred on the midpoint of the 44 metre field"
        - "the next step is surveying the centre region, beginning at the map centre and spiralling out"
        - "spiral srvey center"
        - "survey midfield, spiral"
        - "centr spiral survey go"
        - "spiral from mid map"
        - "do the survey that starts in the centre and winds outward"
        - "I would like an outward spiral covering the area around the field's central point"
        - "not a lawnmower over a quadrant and not a goal point, just the spiral around the centre"
        - "we haven't looked at the area where all the subareas join, please survey it in a spiral"
        - "map the central area by spiralling out from where the quadrants touch"
        - "commence a spiral sweep at the centre of the grid"
        - "launch the center spiral survey"
        - "it would be useful to survey the centre of the field so we know whether anything sits there"
        - "sweep in an expanding spiral around the middle of the whole area"
        - "survey outward in a spiral from the middle of the field, covering the central region"
        - "the mission now is a spiral survey about the centre of the map, please begin"
        - "head to the centre and survey the surroundings in a growing spiral"
        - "centre of the field needs surveying, use the spiral pattern"
        - "do a coil pattern survey out from the map's centre"
        - "operator request: spiral survey at the middle of the area where the four quarters meet"
        - "kindly survey the central region of the field using the spiral manoeuvre from its midpoint"
        - "spiral survey middle pls"
        - "survey the centre not the NE or any other quadrant"
        - "can Zeno spiral around the centre point and survey it"
        - "we need eyes on the centre, run an outward spiral there"
        - "starting from the midpoint between all four goal points, spiral outward and survey"
        - "survey the central patch of the map in a spiral so nothing in the middle is missed"
        - "middle survey with spiral pattern now"
        - "i want a spiral survey centered on the field centre"
        - "cover the ground around the centre of the map by spiralling outward from it"
        - "time for the centre survey, spiral outwards from the middle"
        - "the central area between the quadrants should be surveyed next with a spiral"
      test:
        - start from the very middle of the competition field and spiral outwards looking for objects
        - "the central region between the four quadrants deserves a look, do the spiral pattern there"
        - "I'd like you to explore around the map's midpoint before committing to a quadrant"
        - "coverage of the middle zone is required, begin at the centre and widen the circle"
        - "run the spiral search centred on the field, not on any quadrant"
        - do the survey that starts at the centre of the area and grows outward
        - "central area sweep: spiral from the middle point"
        - have a look at what is in the middle of the field with an expanding spiral
        - "go over the core of the map, the part where all quadrants meet"
        - scan around the midpoint of the whole area in a growing spiral
    cross_gate:
      # Thesis 7.1 lists these for the gate: the same words serve the Zeno mission.
      train:
        - pass through the gate
        - move through the gate
        - pass through
        - cross the gate
        - pass across the gate
        - cross through the gate
        - move across the gate
        - navigate through the gate
        - proceed through the gate
        - advance through the gate
        - go through the gate
        - traverse the gate
        - get through the gate
        - transit the gate
        - pass the gate
        - cross the buoy gate
        - go across the gate
        - pass between the gate buoys
        - "go between the two yellow buoys"
        - "cross the yellow gate"
        - "head through the gate"
        - "gate crossing"
        - "I need you to pass through the gate"
        - "could you cross the gate"
        - "the next thing is crossing the gate"
        - "find the yellow buoys and pass between them"
        - "thread between the two gate buoys"
        - "travel through the gate"
        - "complete the gate crossing"
        - "perform the gate passage"
        - "make it through the gate"
        - "sail through the gate"
        - "steer through the gap between the yellow buoys"
        - "mission: cross the gate"
        - "the gate is made of two yellow buoys, please pass between them to the other side"
        - "slip through the gate"
        - "drive between the yellow gate buoys"
        - "pass through the buoy gate"
        - "cruise through the gate"
        - "go across to the other side of the gate"
        - "execute the gate transit"
        - "we need to get past the gate, so go through it now"
        # added in the third session, written without sight of the test variations
        - "go through the gate in the north-east"
        - "pass between the yellow buoys up in the NE quadrant"
        - "don't just go to the NE goal, actually cross the gate"
        - "find both yellow gate buoys and go through the gap"
        - "get to the other side of the gate"
        - "cross over through the gate now"
        - "gate pls"
        - "do the gate"
        - "now that we reached the waypoint, go through the gate"
        - "could you please pass through the gate for me?"
        - "go through the gap between the two gate buoys"
        - "run the gate crossing mission"
        - "make a pass through the yellow gate to the far side"
        - "thread the needle through the gate"
        - "locate the gate and pass through the middle of it"
        - "go between the two yellow markers of the gate"
        - "cross the gate located in the north-eastern quadrant"
        - "the gate is next, pass through it"
        - "navigate between the pair of yellow buoys"
        - "go thru the gate"
        - "take the vehicle through the gate"
        - "pass through the opening of the gate"
        - "get across the yellow buoy gate"
        - "transit between the gate buoys and come out the other side"
        - "I want the vehicle to cross the gate, not survey around it"
        - "pass through the gate in the top-right part of the field"
        - "swim through the gate"
        - "do the gate passage now"
        - "cross between the two yellow buoys of the gate"
        - "head to the gate and cross it"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "locate the pair of yellow buoys three metres apart and drive the vehicle straight between them"
        - "the next step is getting Zeno through the gate formed by the two yellow buoys"
        - "we still need to complete the passage through the yellow gate"
        - "it would help if the vehicle found the gate and went through to the far side"
        - "head up to the north-east, find the gate and pass through it"
        - "in the upper right of the field there is a gate, go through it"
        - "the gate in the quadrant north of the SE one needs to be crossed, please do so"
        - "not just the NE goal point, find the two yellow buoys there and go between them"
        - "search for the gate buoys and steer through the gap between them"
        - "pass thru gate"
        - "gate cross now"
        - "go thrugh the gate pls"
        - "cros the gate"
        - "yellow gate, go through"
        - "your task is to detect both yellow gate buoys and navigate through the opening they form"
        - "please carry out the gate traversal by passing between the two yellow markers"
        - "I want Zeno to thread through the three metre gap between the yellow buoys"
        - "we need the gate passed before continuing, go through it"
        - "run through the gate once you spot the yellow buoys"
        - "squeeze through the gap in the yellow buoy gate"
        - "cross the gate, do not stop in front of it"
        - "go find the gate and come out on the other side of it"
        - "the mission now is passing the gate made by the yellow buoys"
        - "line up with the gate and drive through the middle"
        - "gate transit please"
        - "steer the vehicle between the two yellow buoys and continue past them"
        - "it would be good to see the vehicle successfully pass through the gate"
        - "pass through the gate in the quadrant diagonally opposite the south-west"
        - "the yellow buoys mark a gate, traverse it from one side to the other"
        - "kindly conduct the gate passage, identifying both yellow buoys and passing between them"
        - "make your way between the yellow gate buoys"
        - "can the vehicle go through the gate now"
        - "through the gate please"
        - "pilot Zeno through the yellow gate"
        - "perform the crossing of the gate formed by the yellow buoy pair"
        - "find the gate, pass through, done"
        - "we are ready for the gate, go through it"
        - "cross between the gate markers in the NE"
        - "navigate the vehicle through the opening between the two yellow buoys so it ends up beyond the gate"
        - "do the yellow buoy gate crossing"
      test:
        - execute gate transit with both reference positions maintained in visual acquisition
        - proceed through the gate aperture maintaining equidistant spacing from the flanking posts
        - gate passage requires navigation through the defined reference channel
        - cross the gate boundary defined by the positioned anchors
        - complete gate traversal by passing through the yellow signal channel
        - transit authorization requires passage through both gate reference positions
        - the gate defines a specific transit corridor that must be followed exactly
        - navigate the gate passage while maintaining proper clearance from the positioned guides
        - gate crossing protocol requires directional passage between both defined positions
        - establish gate clearance by transiting through the complete signal perimeter
    goal_ne:
      train:
        - go to the NE goal
        - go to the north-east goal
        - reach the northeast goal
        - navigate to the NE goal
        - move to the north east goal
        - head to the NE goal
        - go to the center of the NE quadrant
        - reach the north-east subarea center
        - travel to the NE goal point
        - proceed to the northeast goal
        - get to the NE goal
        - go to the goal in the north-east
        - reach the NE waypoint
        - drive to the northeast goal
        - sail to the north-east goal
        - go to the top right goal
        - "go to the NE goal point"
        - "park at the north-east goal"
        - "hold at the northeast goal"
        - "wait at the NE goal"
        - "head for the north east goal"
        - "go to the centre point of the NE quadrant"
        - "move to the middle point of the northeast sector"
        - "I need you at the north-east goal"
        - "could you go to the upper right goal"
        - "the next thing is reaching the NE goal"
        - "navigate to the centre of the northeast quarter"
        - "goal request: NE"
        - "go sit at the middle of the top right quadrant"
        - "reach the center point of the north-east zone"
        - "take the vehicle to the NE subarea center"
        - "we want the vehicle positioned in the middle of the northeast quadrant, so go to that goal and stay there"
        - "head over to the north east quadrant goal"
        - "travel to the central point of the upper right area"
        - "get to the goal of the NE sector"
        - "go to the northeast quarter goal"
        - "move to the goal in the top right part of the map"
        - "reach the NE goal position"
        - "proceed to the middle of the north-east region"
        - "go and wait at the centre of the northeast quadrant"
        # added in the third session, written without sight of the test variations
        - "go to the middle of the north-eastern quadrant and stop there"
        - "just go to the NE goal, no survey"
        - "go to the centre of the gate quadrant, but do not cross the gate yet"
        - "reach the north-east subarea center point, I don't need the area covered"
        - "NE goal"
        - "goto NE goal pls"
        - "navigate to the top-right quarter's centre"
        - "position the vehicle at the centre of the upper right quadrant"
        - "head to the goal point of the quadrant east of the north-west one"
        - "go to the centre of the quadrant above the south-east one"
        - "would you move the vehicle to the north east goal, please?"
        - "drive straight to the northeastern goal"
        - "go to the centre of the quadrant diagonally opposite the buoy field"
        - "since the survey is finished, go park at the NE goal"
        - "only move to the north-east goal, do not survey the quadrant"
        - "head to the goal in the right-hand upper quarter"
        - "reach the midpoint of the NE quarter"
        - "travel to the centre of the top right corner area"
        - "get yourself over to the north east goal"
        - "go to the north-eastern goal position and wait"
        - "set course for the NE subarea centre"
        - "make your way to the middle of the northeast part of the field"
        - "sit at the NE goal point"
        - "the vehicle should be at the centre of the north-east quadrant, go there"
        - "move to the NE goal and stay"
        - "go to the goal next to the gate, without passing through it"
        - "navigate to the goal in the upper right of the map"
        - "go to the centre of the NE zone, no lawnmower"
        - "reach the goal at the centre of the north-east sector"
        - "head to the northeast goal, just the point, not the whole quadrant"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "For the next leg of the mission, bring Zeno to the centre point of the north-east quadrant and hold position there."
        - "Mission briefing: the vehicle transits to the NE quadrant goal and stops, no coverage pattern is required for this leg."
        - "We still need the vehicle sitting at the north-eastern goal before the operators take over."
        - "It would help if Zeno made its way to the middle of the upper-right quarter and waited there."
        - "The next step is a plain transit to the northeast goal, nothing more."
        - "Take Zeno to the centre of the quadrant holding the two yellow buoys, but keep clear of the gate itself."
        - "Head for the goal point lying directly north of the south-east quadrant."
        - "Make for the centre of the quarter on the right of the north-west one."
        - "Proceed to the goal in the quadrant diagonally across from the south-west one."
        - "I'd like the AUV stationed at the NE centre so the crew on the boat can see it easily."
        - "Please position Zeno at the north-east goal so it is close to the gate for a later run."
        - "Not a sweep of the quadrant, just the goal point in the north-east."
        - "dont survey anything just park at the top right goal"
        - "NE centre, go"
        - "nav to NE goal, hold"
        - "go to teh north east goal"
        - "reach the norteast goal point"
        - "Please navigate to the north-east goal position; the target is the centre point only, not the entire quadrant area."
        - "Once you are ready, transit to the upper-right goal and remain there until further notice."
        - "Zeno, proceed to the goal at the heart of the northeast quarter of the field."
        - "What we want now is the vehicle waiting at the NE subarea goal."
        - "Your next destination is the north-eastern quadrant's centre point."
        - "Set the north-east goal as the destination and stop on arrival."
        - "From the map centre, go out towards the upper right corner and stop at the NE quadrant's centre point."
        - "Forget the lawnmower pattern, I only need Zeno at the centre of the NE sector."
        - "Could Zeno be sent to the northeast waypoint in the middle of that quadrant?"
        - "Drive to the centre of the NE square and stop there, no sweep lines."
        - "upper right quadrant middle, go there and stay"
        - "Before the next test we should have the vehicle waiting at the north-east goal."
        - "Head over to the gate side of the field and stop at that quadrant's centre without crossing."
        - "Kindly relocate the vehicle to the northeast goal point."
        - "Bring her to the NE goal and let her sit."
        - "Station keeping at the NE goal point, please."
        - "Instead of covering the north-east quadrant, just reach its centre and hold."
        - "Navigate to the centre of the quadrant that lies north of the SE and east of the NW."
        - "The mission for now is simply to get to the goal of the north-east subarea and stay put."
        - "target: NE quadrant centre"
        - "go up to the north eastern goal n wait"
        - "With the other work done, the vehicle should finish at the NE goal point and remain there."
        - "Transit to the north-east goal; I just want the position reached, no survey and no gate crossing."
      test:
        - bring the vehicle to the middle point of the sector north and east of the centre and hold there
        - I need Zeno parked at the centre of the upper right quarter of the field
        - "navigate toward the north-eastern subarea centre, no survey, just get there"
        - "the north east goal is the next destination, reach it facing north"
        - transit to the fixed point that marks the NE subarea
        - relocate to the goal position of the northeastern quadrant whatever the current heading
        - "destination: goal NE"
        - move the platform until it sits at the north-east goal coordinates
        - go and wait at the point in the centre of the quadrant where the gate lies
        - "set course for the northeast quadrant's goal position and stop there"
    goal_nw:
      train:
        - go to the NW goal
        - go to the north-west goal
        - reach the northwest goal
        - navigate to the NW goal
        - move to the north west goal
        - head to the NW goal
        - go to the center of the NW quadrant
        - reach the north-west subarea center
        - travel to the NW goal point
        - proceed to the northwest goal
        - get to the NW goal
        - go to the goal in the north-west
        - reach the NW waypoint
        - drive to the northwest goal
        - sail to the north-west goal
        - go to the top left goal
        - "go to the NW goal point"
        - "park at the north-west goal"
        - "hold at the northwest goal"
        - "wait at the NW goal"
        - "head for the north west goal"
        - "go to the centre point of the NW quadrant"
        - "move to the middle point of the northwest sector"
        - "I need you at the north-west goal"
        - "could you go to the upper left goal"
        - "the next thing is reaching the NW goal"
        - "navigate to the centre of the northwest quarter"
        - "goal request: NW"
        - "go sit at the middle of the top left quadrant"
        - "reach the center point of the north-west zone"
        - "take the vehicle to the NW subarea center"
        - "we want the vehicle positioned in the middle of the northwest quadrant, so go to that goal and stay there"
        - "head over to the north west quadrant goal"
        - "travel to the central point of the upper left area"
        - "get to the goal of the NW sector"
        - "go to the northwest quarter goal"
        - "move to the goal in the top left part of the map"
        - "reach the NW goal position"
        - "proceed to the middle of the north-west region"
        - "go and wait at the centre of the northwest quadrant"
        # added in the third session, written without sight of the test variations
        - "go to the middle of the north-western quadrant and stop there"
        - "just go to the NW goal, no survey"
        - "go to the centre of the quadrant to the left of the gate quadrant"
        - "reach the north-west subarea center point, no need to cover the area"
        - "NW goal"
        - "goto NW goal pls"
        - "navigate to the top-left quarter's centre"
        - "position the vehicle at the centre of the upper left quadrant"
        - "head to the goal point of the quadrant above the buoy field"
        - "go to the centre of the quadrant diagonally opposite the south-east one"
        - "would you move the vehicle to the north west goal, please?"
        - "drive straight to the northwestern goal"
        - "go to the goal north of the south-west quadrant"
        - "now that the centre has been surveyed, go park at the NW goal"
        - "only move to the north-west goal, do not survey the quadrant"
        - "head to the goal in the left-hand upper quarter"
        - "reach the midpoint of the NW quarter"
        - "travel to the centre of the top left corner area"
        - "get yourself over to the north west goal"
        - "go to the north-western goal position and wait"
        - "set course for the NW subarea centre"
        - "make your way to the middle of the northwest part of the field"
        - "sit at the NW goal point"
        - "the vehicle should be at the centre of the north-west quadrant, go there"
        - "move to the NW goal and stay"
        - "go to the goal in the far upper-left corner area"
        - "navigate to the goal in the upper left of the map"
        - "go to the centre of the NW zone, no lawnmower"
        - "reach the goal at the centre of the north-west sector"
        - "go to the goal in the northwest, just reach it, don't sweep"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "Zeno is to proceed to the north-west goal, that is the centre of the upper-left quadrant, and wait there for further orders."
        - "According to today's schedule, the vehicle ends this leg at the centre point of the NW subarea, with no lawnmower coverage."
        - "There's one thing left: getting Zeno to the northwest goal and leaving it there."
        - "It would be great to have the vehicle parked in the middle of the top-left quarter."
        - "Up next, a straight run to the NW goal point."
        - "Go to the centre of the quadrant west of the one that has the gate."
        - "Aim for the goal directly above the south-west quadrant."
        - "Head for the midpoint of the quadrant diagonally opposite the south-east quarter."
        - "Drive to the centre of the northern quadrant without the gate."
        - "Move to the goal that sits left of the north-east quadrant."
        - "Get the AUV to the NW goal so it's well out of the way of the gate trials."
        - "Put the vehicle at the north-west goal point; we need the position, not a map of the area."
        - "I'm not asking for a sweep, only the northwest goal."
        - "no survey needed, head to the top left goal and hold"
        - "NW centre pls"
        - "nw goal, go"
        - "gotta get to the NW goal asap"
        - "go to the nort west goal"
        - "reach the northwset goal point"
        - "northwest quad centre then stay"
        - "Please steer the vehicle to the centre of the north-western quadrant and remain stationary on arrival; no coverage pattern is wanted."
        - "When everything is ready, transit to the upper-left goal position and stay until told otherwise."
        - "Zeno, your destination is the central point of the north-western part of the field."
        - "We need the AUV holding at the NW subarea goal for the next phase."
        - "Next waypoint: the north-west quadrant's centre, then stop."
        - "Set the northwest goal as target and halt there."
        - "Leave the map centre heading up and to the left, and stop at the NW quadrant centre point."
        - "Steer toward the top left corner but stop at the centre of that quarter, not at the corner."
        - "Coverage is not needed, I only want the vehicle at the middle of the north-west sector."
        - "Goal for this leg: centre of the NW quadrant."
        - "Is it possible to send the vehicle over to the north-west goal in the middle of that quadrant?"
        - "Reposition to the northwestern goal and wait there quietly."
        - "Cruise to the goal located above the south-west quadrant and to the left of the north-east one."
        - "upper left middle point, hold there"
        - "Before the demo, the vehicle should already be waiting at the north-west goal."
        - "Kindly move Zeno to the northwestern goal position."
        - "Send her to the NW goal and let her idle there."
        - "Loiter at the north-west goal point until further notice."
        - "Rather than surveying the north-western quadrant, just reach its centre point and wait."
        - "Transit to the NW goal point and hold; the buoys and the gate are not part of this task."
      test:
        - bring the vehicle to the middle point of the sector north and west of the centre and hold there
        - I need Zeno parked at the centre of the upper left quarter of the field
        - "navigate toward the north-western subarea centre, no survey, just get there"
        - "the north west goal is the next destination, reach it facing north"
        - transit to the fixed point that marks the NW subarea
        - relocate to the goal position of the northwestern quadrant whatever the current heading
        - "destination: goal NW"
        - move the platform until it sits at the north-west goal coordinates
        - go and wait at the point in the centre of the quadrant left of the gate
        - "set course for the northwest quadrant's goal position and stop there"
    goal_se:
      train:
        - go to the SE goal
        - go to the south-east goal
        - reach the southeast goal
        - navigate to the SE goal
        - move to the south east goal
        - head to the SE goal
        - go to the center of the SE quadrant
        - reach the south-east subarea center
        - travel to the SE goal point
        - proceed to the southeast goal
        - get to the SE goal
        - go to the goal in the south-east
        - reach the SE waypoint
        - drive to the southeast goal
        - sail to the south-east goal
        - go to the bottom right goal
        - "go to the SE goal point"
        - "park at the south-east goal"
        - "hold at the southeast goal"
        - "wait at the SE goal"
        - "head for the south east goal"
        - "go to the centre point of the SE quadrant"
        - "move to the middle point of the southeast sector"
        - "I need you at the south-east goal"
        - "could you go to the lower right goal"
        - "the next thing is reaching the SE goal"
        - "navigate to the centre of the southeast quarter"
        - "goal request: SE"
        - "go sit at the middle of the bottom right quadrant"
        - "reach the center point of the south-east zone"
        - "take the vehicle to the SE subarea center"
        - "we want the vehicle positioned in the middle of the southeast quadrant, so go to that goal and stay there"
        - "head over to the south east quadrant goal"
        - "travel to the central point of the lower right area"
        - "get to the goal of the SE sector"
        - "go to the southeast quarter goal"
        - "move to the goal in the bottom right part of the map"
        - "reach the SE goal position"
        - "proceed to the middle of the south-east region"
        - "go and wait at the centre of the southeast quadrant"
        # added in the third session, written without sight of the test variations
        - "go to the middle of the south-eastern quadrant and stop there"
        - "just go to the SE goal, no survey"
        - "go to the centre of the quadrant just below the gate quadrant"
        - "reach the south-east subarea center point, the area doesn't need covering"
        - "SE goal"
        - "goto SE goal pls"
        - "navigate to the bottom-right quarter's centre"
        - "position the vehicle at the centre of the lower right quadrant"
        - "head to the goal point of the quadrant east of the buoy field"
        - "go to the centre of the quadrant diagonally opposite the north-west one"
        - "would you move the vehicle to the south east goal, please?"
        - "drive straight to the southeastern goal"
        - "go to the goal south of the north-east quadrant"
        - "since the gate is crossed, go park at the SE goal"
        - "only move to the south-east goal, do not survey the quadrant"
        - "head to the goal in the right-hand lower quarter"
        - "reach the midpoint of the SE quarter"
        - "travel to the centre of the bottom right corner area"
        - "get yourself over to the south east goal"
        - "go to the south-eastern goal position and wait"
        - "set course for the SE subarea centre"
        - "make your way to the middle of the southeast part of the field"
        - "sit at the SE goal point"
        - "the vehicle should be at the centre of the south-east quadrant, go there"
        - "move to the SE goal and stay"
        - "go to the goal in the far lower-right corner area"
        - "navigate to the goal in the lower right of the map"
        - "go to the centre of the SE zone, no lawnmower"
        - "reach the goal at the centre of the south-east sector"
        - "go to the goal to the right of the south-west quadrant"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "For this phase the AUV must reach the centre point of the south-east quadrant and stay there; no survey of the area is expected."
        - "Operational note: Zeno's objective right now is the SE goal, centre of the lower-right quarter, followed by a hold."
        - "Still outstanding: moving the vehicle to the southeast goal point."
        - "It'd make sense to bring Zeno down to the middle of the bottom-right quarter and keep it there."
        - "The upcoming task is a transit to the south-east goal, that's all."
        - "Head to the centre of the quadrant directly south of the gate."
        - "Go to the goal in the quarter to the right of the south-west buoy area, but don't look for buoys."
        - "Cross the map diagonally away from the NW quarter and stop at the centre of the quadrant on the other side."
        - "Proceed to the centre of the southern quadrant that lies on the east side."
        - "Drive to the goal under the north-east quadrant."
        - "Position the vehicle at the SE centre so we can recover it from the lower right later."
        - "Bring Zeno to the south-east goal; we want it there, we don't need the area mapped."
        - "Not the whole south-east quadrant, only its centre point."
        - "skip coverage go straight to the bottom right goal"
        - "SE centre"
        - "se goal go"
        - "straight to SE goal and wait"
        - "go to the south eats goal"
        - "reach the southeats goal pt"
        - "SE quadrant middle, hold there"
        - "Kindly guide the vehicle to the centre point of the south-eastern quadrant and stop once there, without any lawnmower sweep."
        - "As soon as you can, get over to the lower-right goal and hold position until we call."
        - "Zeno, make the centre of the southeastern part of the field your destination."
        - "Next we need the AUV waiting at the SE subarea goal."
        - "Waypoint: south-east quadrant centre, stop there."
        - "Go down and to the right from the map centre and halt at the SE quadrant's centre point."
        - "Head towards the bottom right corner, stopping at the middle of that quarter rather than the corner."
        - "No lawnmower this time, I just want Zeno at the middle of the south-east sector."
        - "Would you be able to bring the vehicle to the south-east goal in the middle of that quadrant?"
        - "Relocate to the southeastern goal and stay there."
        - "Go to the quadrant south of the NE and east of the SW, and stop at its centre."
        - "lower right middle point then hold"
        - "Ahead of the next run we'd like the vehicle parked at the south-east goal."
        - "Please move Zeno to the southeastern goal position."
        - "Take her down to the SE goal and leave her there."
        - "Hover at the south-east goal point until told otherwise."
        - "Instead of a survey of the south-eastern quadrant, simply reach the centre point and wait."
        - "Go to the centre of the SE quadrant, the one where plan A would search, but do not map any buoys, only reach the goal."
        - "The SE goal is the only target now; go there and stop."
        - "Move to the goal point in the south-east, no survey and no buoy work."
      test:
        - bring the vehicle to the middle point of the sector south and east of the centre and hold there
        - I need Zeno parked at the centre of the lower right quarter of the field
        - "navigate toward the south-eastern subarea centre, no survey, just get there"
        - "the south east goal is the next destination, reach it facing north"
        - transit to the fixed point that marks the SE subarea
        - relocate to the goal position of the southeastern quadrant whatever the current heading
        - "destination: goal SE"
        - move the platform until it sits at the south-east goal coordinates
        - go and wait at the point in the centre of the quadrant below the gate
        - "set course for the southeast quadrant's goal position and stop there"
    goal_sw:
      train:
        - go to the SW goal
        - go to the south-west goal
        - reach the southwest goal
        - navigate to the SW goal
        - move to the south west goal
        - head to the SW goal
        - go to the center of the SW quadrant
        - reach the south-west subarea center
        - travel to the SW goal point
        - proceed to the southwest goal
        - get to the SW goal
        - go to the goal in the south-west
        - reach the SW waypoint
        - drive to the southwest goal
        - sail to the south-west goal
        - go to the bottom left goal
        - "go to the SW goal point"
        - "park at the south-west goal"
        - "hold at the southwest goal"
        - "wait at the SW goal"
        - "head for the south west goal"
        - "go to the centre point of the SW quadrant"
        - "move to the middle point of the southwest sector"
        - "I need you at the south-west goal"
        - "could you go to the lower left goal"
        - "the next thing is reaching the SW goal"
        - "navigate to the centre of the southwest quarter"
        - "goal request: SW"
        - "go sit at the middle of the bottom left quadrant"
        - "reach the center point of the south-west zone"
        - "take the vehicle to the SW subarea center"
        - "we want the vehicle positioned in the middle of the southwest quadrant, so go to that goal and stay there"
        - "head over to the south west quadrant goal"
        - "travel to the central point of the lower left area"
        - "get to the goal of the SW sector"
        - "go to the southwest quarter goal"
        - "move to the goal in the bottom left part of the map"
        - "reach the SW goal position"
        - "proceed to the middle of the south-west region"
        - "go and wait at the centre of the southwest quadrant"
        # added in the third session, written without sight of the test variations
        - "go to the middle of the south-western quadrant and stop there"
        - "just go to the SW goal, no survey"
        - "go to the centre of the buoy field quadrant, without mapping the buoys"
        - "reach the south-west subarea center point, no coverage needed"
        - "SW goal"
        - "goto SW goal pls"
        - "navigate to the bottom-left quarter's centre"
        - "position the vehicle at the centre of the lower left quadrant"
        - "head to the goal point of the quadrant diagonally opposite the gate"
        - "go to the centre of the quadrant below the north-west one"
        - "would you move the vehicle to the south west goal, please?"
        - "drive straight to the southwestern goal"
        - "go to the goal west of the south-east quadrant"
        - "now that the north-east is surveyed, go park at the SW goal"
        - "only move to the south-west goal, do not survey the quadrant"
        - "head to the goal in the left-hand lower quarter"
        - "reach the midpoint of the SW quarter"
        - "travel to the centre of the bottom left corner area"
        - "get yourself over to the south west goal"
        - "go to the south-western goal position and wait"
        - "set course for the SW subarea centre"
        - "make your way to the middle of the southwest part of the field"
        - "sit at the SW goal point"
        - "the vehicle should be at the centre of the south-west quadrant, go there"
        - "move to the SW goal and stay"
        - "go to the goal in the far lower-left corner area"
        - "navigate to the goal in the lower left of the map"
        - "go to the centre of the SW zone, no lawnmower"
        - "reach the goal at the centre of the south-west sector"
        - "head to the SW goal, just the point, not the whole quadrant"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "Your task for this leg is to transit to the south-west goal, the centre of the lower-left quadrant, and remain there without surveying."
        - "Schedule for the next few minutes: Zeno reaches the SW goal point and holds; no coverage or buoy mapping is required."
        - "Still on the list: sending the vehicle to the southwest goal."
        - "It would be handy to have Zeno waiting at the middle of the bottom-left quarter."
        - "Coming up: a direct transit to the SW goal point, and nothing else."
        - "Head to the goal point south of the NW quarter."
        - "Make for the quarter at the far corner from the gate and stop at its centre."
        - "Move to the centre of the quadrant to the left of the south-eastern one."
        - "Drive to the centre of the southern quadrant on the west side."
        - "Go to the centre of the quadrant where the coloured buoys actually are, just to the goal, no mapping or manoeuvres."
        - "Put the vehicle at the SW centre so it's ready for later work."
        - "Get Zeno to the south-west goal; we only need it there, not the quadrant covered."
        - "Only the centre point of the south-west quadrant, not a sweep."
        - "no lawnmower, go to the bottom left goal n stay"
        - "SW centre"
        - "sw goal now"
        - "hit the SW goal and hold"
        - "go to the sout west goal"
        - "reach the southwets goal point"
        - "SW quad middle hold"
        - "Please direct the vehicle to the centre point of the south-western quadrant and stop there once it arrives, with no coverage pattern."
        - "When you're set, move to the lower-left goal and hold position until instructed."
        - "Zeno, take the central point of the southwestern part of the field as your destination."
        - "Our next requirement is Zeno idling at the goal of the SW subarea."
        - "Destination: south-west quadrant centre, stop on arrival."
        - "From the middle of the map, head down and to the left and stop at the centre of the SW quadrant."
        - "Go toward the lower left corner, but stop at the centre of that quarter and not at the edge."
        - "Coverage isn't needed; just bring Zeno to the middle of the south-west sector."
        - "Any chance you could take the vehicle to the south-west goal at the centre of that quadrant?"
        - "Relocate to the southwestern goal position and stay."
        - "Stop at the centre of the quadrant south of the NW and west of the SE."
        - "bottom left middle point, wait there"
        - "Before we begin the next trial, the vehicle should be parked at the south-west goal."
        - "Please bring Zeno over to the southwestern goal position."
        - "Run her down to the SW goal and let her wait."
        - "Hold station at the south-west goal point for now."
        - "Don't survey the south-western quadrant; reach its centre and wait there."
        - "The SW goal is the only destination now; go there and stop."
        - "Just reach the middle of the south-west quarter and leave the buoys alone."
        - "Go down the west side of the field to the centre of the lower quadrant and stop."
      test:
        - bring the vehicle to the middle point of the sector south and west of the centre and hold there
        - I need Zeno parked at the centre of the lower left quarter of the field
        - "navigate toward the south-western subarea centre, no survey, just get there"
        - "the south west goal is the next destination, reach it facing north"
        - transit to the fixed point that marks the SW subarea
        - relocate to the goal position of the southwestern quadrant whatever the current heading
        - "destination: goal SW"
        - move the platform until it sits at the south-west goal coordinates
        - go and wait at the centre of the quadrant where the buoy field lies without mapping it
        - "set course for the southwest quadrant's goal position and stop there"
    goal_received: &goal_received
      train:
        - reach the waypoint
        - go to the waypoint
        - go to the received goal
        - reach the received waypoint
        - go to the received coordinates
        - move to the waypoint
        - navigate to the waypoint
        - head to the waypoint
        - reach the waypoint from the UAV
        - go to the waypoint sent by the UAV
        - reach the goal we received
        - go to the given coordinates
        - travel to the received goal
        - reach the target position
        - proceed to the waypoint
        - get to the waypoint
        - reach the destination
        - navigate to the goal
        - "go to the waypoint from the UAV"
        - "reach the waypoint the drone sent"
        - "head for the received waypoint"
        - "navigate to the coordinates we received"
        - "I need you to reach the received goal"
        - "could you go to the waypoint given by the judges"
        - "the next thing is reaching the received waypoint"
        - "waypoint request: go to the received coordinates"
        - "move to the goal sent by the UAV"
        - "sail to the received waypoint"
        - "drive to the waypoint we were given"
        - "travel to the waypoint shared by the aerial drone"
        - "the UAV has sent us a waypoint, please go there"
        - "reach the coordinates provided by the judges"
        - "go to the received position"
        - "get to the goal we were sent"
        - "head to the received target"
        - "make your way to the received goal"
        - "set course for the received coordinates"
        - "we just received a goal from the UAV survey, so navigate to it autonomously"
        - "reach the received destination"
        - "go to the given waypoint"
        - "navigate to the waypoint in the UAV message"
        - "move to the received goal position"
        - "reach the received goal"
        - "go to the UAV waypoint"
        - "navigate to the received goal"
        - "head to the coordinates we got from the UAV"
        - "I need the vehicle at the received waypoint"
        - "could you take us to the received coordinates"
        - "the next thing is going to the waypoint"
        - "go to the received waypoint"
        - "sail to the goal we received"
        - "move to the given waypoint"
        - "travel to the received coordinates"
        - "proceed to the waypoint sent by the judges"
        - "reach the position received from the drone"
        - "get to the received goal"
        - "drive to the received waypoint"
        - "head for the waypoint given to us"
        - "we have a waypoint from the UAV, go and reach it"
        - "go reach the waypoint"
        - "navigate to the given goal"
        - "steer to the received waypoint"
        - "make your way to the coordinates sent by the UAV"
        - "go to the target we received"
        - "please reach the received destination point"
        - "the judges gave us a goal, navigate there"
        # added in the third session, written without sight of the test variations
        - "go to the coordinates the judges gave us"
        - "head to the point the drone spotted"
        - "navigate to the waypoint sent from the aerial vehicle"
        - "reach the received waypoint and face east"
        - "received goal, go"
        - "go to the goal point we were handed by the UAV"
        - "move to the position in the message from the judges"
        - "the aerial drone found a target location, please drive there"
        - "navigate to the lat/long we received"
        - "proceed to the received target point"
        - "could you please get the vehicle to the received waypoint?"
        - "reach the waypoint provided by the UAV team"
        - "go to the waypoint, the one from the judges"
        - "goto the received waypoint asap"
        - "head over to the coordinates the drone transmitted"
        - "the UAV survey gave us a goal; reach it, not any quadrant goal"
        - "steer toward the goal coordinates from the UAV"
        - "travel to the point given in the judges' message"
        - "reach the waypoint coming from the drone"
        - "we got a position from above, go to that waypoint"
        - "move the vehicle to the external goal we received"
        - "drive to the target coordinates given by the organisers"
        - "navigate straight to the received location"
        - "go to the goal the judges sent"
        - "reach the waypoint from the UAV and stop there"
        - "first task: go to the received waypoint"
        - "get to the coordinates handed over by the aerial drone"
        - "make for the waypoint we were sent"
        - "go to the received waypoint, that's the first RAMI task"
        - "pls reach the waypoint the uav gave"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "the surface team has just radioed a goal position, please navigate the vehicle there and hold once you arrive"
        - "once the receiver gets the coordinates from the UAV, proceed autonomously to that location and stop there"
        - "we still need to reach the waypoint that the drone transmitted a few minutes ago"
        - "it would help if Zeno went to the goal that came in over the radio"
        - "the next step is to follow the message we received and drive to the position it contains"
        - "not a quadrant centre this time, go to the goal the UAV sent us"
        - "ignore the four quadrant goals, the target is the position from the surface team"
        - "mission briefing: the aerial vehicle has located a point of interest and transmitted its coordinates; navigate the AUV to that point"
        - "proceed to the coordinates the operator just sent over the link"
        - "go where the received message tells you to go"
        - "the drone relayed a target location to us, so take Zeno to it"
        - "head to the waypoint the operator pushed to the vehicle"
        - "navigate to the position that arrived through the acoustic receiver"
        - "the UAV spotted something from the air and sent the spot, get the vehicle over there"
        - "rcvd goal - navigate"
        - "goto uav wp"
        - "nav to rx coords"
        - "go to recieved waypoint pls"
        - "reach the goal point the surface crew transmitted"
        - "head towards the goal transmitted by radio"
        - "we were handed a set of coordinates by the surface team; please drive to them and stop"
        - "your destination is the goal sent from the UAV, please make your way there"
        - "take the vehicle to the location contained in the last message"
        - "could the AUV travel to the waypoint that the receiver picked up"
        - "move to whatever goal the drone sends us"
        - "the surface team wants Zeno at the point they messaged, go there"
        - "navigate to the externally provided goal position"
        - "steer to the goal coordinates that came in from above"
        - "continue to the waypoint we got over the radio link"
        - "now go to the target the UAV communicated, no survey needed"
        - "i want zeno at the goal the drone passed us"
        - "the coordinates from the receiver are in, head there now"
        - "use the received goal as the destination and drive there"
        - "travel to the target position the organisers transmitted to us"
        - "approach the goal point that was uploaded by the operator"
        - "we have an incoming goal from the aerial drone, please go to it"
        - "the priority now is reaching the position the UAV reported"
        - "the waypoint from the surface team is loaded, go reach it"
        - "go to the spot marked in the UAV's message and hold position there"
        - "drive to the position we received, not to any of the quadrant centres"
      test:
        - acquire the externally transmitted coordinates and then bring the vehicle to that exact spot
        - "the destination has been broadcast by the surface team, proceed there without delay"
        - I would like the vehicle positioned at the goal that the receiver is expected to provide
        - "the drone has shared the location of a waypoint, reach it in autonomous navigation"
        - navigate toward the communicated target location and hold position once there
        - "relocate the platform to the waypoint, whatever the current heading happens to be"
        - the mission requires arrival at the destination before anything else is attempted
        - compute a path to the goal point and follow it until it is reached
        - "reach the position defined by the target coordinates, ignoring any floating debris"
        - steer to the waypoint that marks the start of the competition course
    map_buoys: &map_buoys
      train:
        - map the buoy area
        - map the area with buoys
        - create a map of the buoy area
        - map the buoy field
        - chart the buoy area
        - map out the buoy area
        - map the buoys zone
        - build a map of the buoy area
        - map the region with the buoys
        - make a map of the buoy zone
        - generate a map of the buoy area
        - map the area of the buoys
        - find all the buoys
        - locate every buoy in the area
        - map the coloured buoys
        - produce a geo-localized map of the buoys
        - map the buoy area with plan A
        - find the positions of the buoys
        - "map the coloured buoy area"
        - "map all the buoys"
        - "find every buoy in the buoy area"
        - "I need a map of the buoy area"
        - "could you map the buoy field"
        - "the next thing is mapping the coloured buoys"
        - "mapping request: buoy area"
        - "produce a map with the positions of all the buoys"
        - "locate all the coloured buoys and map them"
        - "chart the buoy field"
        - "survey the buoy area and find every buoy"
        - "build a geo-localized map of the buoy field"
        - "the judges want a geo-referenced map of every coloured buoy, so please map the buoy area"
        - "map where the buoys are"
        - "record the position of each buoy in the buoy area"
        - "search the buoy area until all buoys are found"
        - "do the buoy mapping"
        - "find the coloured buoys and their positions"
        - "map the buoy area now"
        - "create a buoy map"
        - "go map the buoys"
        - "scan the buoy zone and locate every buoy"
        - "draw up a map of all the coloured buoys"
        - "run the buoy area mapping"
        - "map the buoys"
        - "map the coloured buoy field"
        - "do a map of the buoy area"
        - "I want a map of all the buoys"
        - "could you map the area with the coloured buoys"
        - "the next thing is the buoy map"
        - "buoy mapping, please"
        - "find and map all the coloured buoys"
        - "chart the buoy zone"
        - "locate all buoys and build their map"
        - "map every buoy in the area"
        - "produce the buoy area map"
        - "give me a geo-localized map of the buoy positions"
        - "find the locations of all the buoys"
        - "map out the buoy field"
        - "generate a map of the coloured buoys"
        - "we need every buoy position, so survey the buoy area and map them"
        - "start mapping the buoys"
        - "carry out the buoy area mapping"
        - "search the buoy area and map every buoy"
        - "make the buoy map"
        - "map the positions of the coloured buoys"
        - "identify and map the buoys in the buoy area"
        - "go and map the buoy area"
        # added in the third session, written without sight of the test variations
        - "find the red, white and black buoys and record where they are"
        - "make a geo-referenced map of all the buoys"
        - "buoy map pls"
        - "locate and chart each buoy"
        - "survey the buoy area until every buoy has been located"
        - "I need the positions of all the coloured buoys, map them"
        - "go find all the buoys and put them on the map"
        - "could you please build the buoy map?"
        - "now that the gate is done, map the buoys"
        - "map the buoys, don't do the moves yet"
        - "find where each coloured buoy is"
        - "mapping of the buoy field, please"
        - "record every buoy position"
        - "search for all the coloured buoys and map their locations"
        - "map the buoys for the judges"
        - "scan the area and localise all the buoys"
        - "let's map the buoys next"
        - "map the coloured buoys, no manoeuvres around them"
        - "draw a map showing where all the buoys are"
        - "look for all of the buoys and log their positions"
        - "map all coloured buoys in the competition area"
        - "geo-localise all the buoys"
        - "get a full map of the buoys"
        - "the moves can wait, map the buoys first"
        - "we're past the gate; now find and map all the coloured buoys"
        - "mission: buoy mapping"
        - "detect all the buoys and store them in a map"
        - "map the coloured buoys, not the yellow gate ones"
        - "map the buoy area, I need the positions before the moves"
        - "hey, map all the buoys for me"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "Please carry out the buoy area mapping so that we have a geo-referenced position for every coloured buoy on the field."
        - "For the next phase of the mission, Zeno should locate each black, red and white buoy and record its coordinates on a map."
        - "The next step is to build a complete map of the coloured buoys in the buoy area."
        - "We still need the locations of all the coloured buoys, so go and chart them."
        - "It would help if you could put every coloured buoy on the map before we plan anything else."
        - "Run the standard buoy mapping mission and report each buoy position."
        - "Execute plan A for the buoy area: find and map every coloured buoy."
        - "Look for the coloured buoys in the south-east quadrant and map each one you find."
        - "Primary plan: chart all the coloured buoys."
        - "no manoeuvres needed, only a map showing where each coloured buoy sits"
        - "buoy posns on the map pls"
        - "mapp the bouy area"
        - "locate every colored buoy and log the coordinates"
        - "Map the buoy field so the team knows exactly what is out there and where."
        - "Before any buoy manoeuvres, we need a full positional map of the black, red and white buoys."
        - "Zeno, your task is to detect the coloured buoys in the buoy area and store each one's position in a georeferenced map."
        - "Can you work out where all the coloured buoys are and chart them for me"
        - "i want every buoy charted"
        - "buoy area map, go"
        - "The organisers require a map of the coloured buoys, so please produce it with the first plan."
        - "Start with plan A and map the coloured buoys."
        - "Let's get the buoy positions mapped; we don't need any diamonds or turns around them yet."
        - "Search the SE quadrant for the coloured buoys and put every one on the map."
        - "map buoys standard plan"
        - "Compile a map that marks the position and colour of each buoy in the buoy area."
        - "What we need now is a buoy map, not a trip to a goal point."
        - "Don't react to the buoys, just find them and put them on the map."
        - "localize the black red and white buoys and map them"
        - "Head to the buoy area and register the location of every coloured buoy you detect."
        - "We can't plan the buoy moves until the buoys are mapped, so map them now."
        - "Chart the positions of all the colored buoys using the default plan."
        - "The buoy field has not been mapped yet; please take care of that."
        - "Produce a geo-referenced chart of all coloured buoys in the competition area."
        - "plan A buoy mapping, execute"
        - "i need to know where each buoy is, map them all"
        - "Identify each coloured buoy, note its position, and build the buoy map from those detections."
        - "go find the colored bouys and map em"
        - "Mapping task: every coloured buoy, with its location, on a single map."
        - "Look in the south-eastern quadrant for the buoys and produce a map of their positions."
        - "Time to map the buoy area so we know what lies there."
      test:
        - "the buoy area needs to be charted in detail, with the position of every coloured buoy"
        - put together a map of the zone where the buoys are expected to be
        - "mapping time: the buoy area, every buoy located"
        - provide a geo-localized map with the buoy positions of the coloured buoy area
        - "could you build the chart of that buoy region for me, with all detected buoys"
        - go over the buoy zone and record where each buoy of colour lies
        - cartography of the buoy area is required before the next phase
        - "the area with the buoys must be mapped, locate each of them"
        - establish a verified map of the buoys scattered in the competition area
        - map the coloured buoy area so that the judges get every buoy position
    map_buoys_b:
      train:
        - map the buoy area with plan B
        - map the buoys with the backup plan
        - use plan B to map the buoy area
        - map the buoy area B
        - map the buoy area in the south-west
        - map the buoys in the southwest area
        - map the other buoy area
        - run the second plan for the buoy map
        - map the buoy field with the alternative area
        - chart the buoys with plan B
        - use the backup area to find all the buoys
        - try the plan B buoy map
        - map the buoy area with the second plan
        - switch to plan B and map the buoys
        - map the southwest buoy field
        - run map buoy area B
        - "map the buoys using plan B"
        - "go with plan B for the buoy map"
        - "map the buoy area in the SW"
        - "map the south west buoy area"
        - "I need the buoy map done with plan B"
        - "could you map the buoys in the south-west instead"
        - "the next thing is plan B for mapping the buoys"
        - "mapping request: buoy area, plan B"
        - "use the alternative area to map the buoys"
        - "map the buoys in the bottom left buoy area"
        - "fall back to plan B and map the buoy area"
        - "plan A did not find all the buoys, so map the buoy area in the southwest with plan B"
        - "map the backup buoy area"
        - "search the southwest buoy area and find every buoy"
        - "chart the buoy field with the second plan"
        - "run the backup plan for the buoy mapping"
        - "map the coloured buoys in the SW buoy area"
        - "try the other area to map the buoys"
        - "build the buoy map using the south-west area"
        - "execute map buoy area B"
        - "use the secondary plan to map all the buoys"
        - "the buoys are probably in the south west, so map that buoy area with plan B"
        - "map the buoys with the fallback plan"
        - "locate all the buoys in the southwest area using plan B"
        # added in the third session, written without sight of the test variations
        - "map the buoys using the alternative plan"
        - "go with the B option for mapping the buoys"
        - "map the buoy field in the south-western quadrant"
        - "map the buoys in the bottom-left quarter of the field"
        - "map the buoys in the quadrant diagonally opposite the gate"
        - "the SE area had no buoys, so map the buoy area in the southwest instead"
        - "plan B: buoy mapping"
        - "don't search the south-east again, map the buoys in the south-west"
        - "B plan for the buoy mapping, go"
        - "map the buoys in the lower left part of the map"
        - "use the second buoy area to map all the buoys"
        - "buoy mapping, backup plan"
        - "find all the buoys in the south-west buoy field and map them"
        - "chart the buoys over in the SW quadrant"
        - "could you map the buoys with plan B, please?"
        - "fallback: map the buoy field down in the southwest"
        - "switch to the backup and chart the buoy field"
        - "map the buoys in the quadrant below the north-west one"
        - "map the buoys in the quadrant west of the south-east one"
        - "let's try B for the buoy map"
        - "locate all the buoys with the plan B mapping"
        - "map the buoys in the southwestern sector, where the buoy field actually is"
        - "plan A was a miss, map the buoys with plan B"
        - "chart every buoy down in the lower-left quadrant"
        - "go for the alternative buoy map in the SW"
        - "repeat the buoy search in the other area, plan B"
        - "map the coloured buoys using the south west area"
        - "not plan A: map the buoys with plan B"
        - "the buoys are in the south-west, map them there"
        - "use the secondary buoy area for the mapping"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "Since the coloured buoys were not found in the south-east, switch to the backup plan and map the buoy area in the south-west."
        - "The next step is plan B: locate every coloured buoy in the south-west buoy area and record its position."
        - "We still need the buoy map, so please run the alternative plan over the SW buoy field."
        - "It would help if you mapped the buoys in the lower-left quadrant, where they actually are."
        - "Plan A came back empty; carry out the fallback mapping of the buoys in the other area."
        - "map buoys plan b"
        - "buoy map B pls"
        - "mapp the bouys in the south west"
        - "Execute the secondary buoy mapping plan and geo-localise every black, red and white buoy."
        - "Map the coloured buoys in the quadrant directly south of the north-west one."
        - "Chart the buoys in the quadrant to the west of the south-east quadrant, using plan B."
        - "Map the buoys in the quarter of the field diagonally opposite the quadrant that holds the gate."
        - "Not the south-east this time: map the coloured buoys over in the south-west buoy area."
        - "The buoys really lie in the SW, so build the buoy map there with plan B."
        - "switch to backup, map the buoys"
        - "Go with the alternative: find and map every coloured buoy in the south-western area."
        - "For the next phase, Zeno should use plan B and produce a georeferenced map of all the coloured buoys."
        - "Use the fallback buoy area and put every buoy on the map."
        - "Map the buoys in the bottom left of the field so we know where each one is."
        - "Plan B please, locate all the colored buoys and chart them."
        - "No luck in the SE, try the backup area and map the buoys."
        - "Map the buoys, but in the alternative buoy area rather than the standard one."
        - "Run the B variant of the buoy area mapping."
        - "the buoys arent in the south east, map the sw buoy area"
        - "Please produce the buoy map using the second buoy area, the one in the south-west."
        - "Could you map all the buoys with the backup plan so the judges get their positions?"
        - "Head down to the south-west buoy field and record the location of every coloured buoy."
        - "Chart the buoys in the quadrant beneath the upper-left one."
        - "Buoy mapping using the secondary area, no manoeuvres around the buoys."
        - "We have switched to plan B; the first job is mapping the buoys."
        - "Fallback mapping: coloured buoys, SW area."
        - "The primary plan did not find the buoys, so use plan B to locate and map them all."
        - "Localise every buoy in the south-western buoy area and store the positions in a map."
        - "plan b buoy field map go"
        - "i want the buoy map from the other area, plan B"
        - "Don't use the south-east quadrant; chart the buoys in the lower-left part of the map."
        - "The next thing we need is the plan B map of the buoy area, with every buoy position."
        - "With plan B, map the buoys on the west side of the southern half of the field."
        - "Please identify and map all the coloured buoys in the alternative area in the SW."
        - "Map the buoys where plan A did not look, in the south-western buoy field."
      test:
        - "plan A did not pay off last time, so chart the coloured buoys using the alternative survey area"
        - "the buoys are probably in the other zone, build their map with the backup configuration"
        - "go for the secondary buoy mapping mission, the one over the south western field"
        - "I want the buoy positions mapped, but with the fallback plan rather than the first one"
        - "buoy map: plan B area"
        - produce the geo-localized buoy map from the survey of the southwest field
        - use the contingency mission to locate every buoy of colour
        - the mapping should be done on the alternative buoy area this time
        - "repeat the buoy mapping elsewhere: the backup zone in the south west"
        - chart the buoy field with the second of the two prepared plans
    buoy_moves: &buoy_moves
      train:
        - perform the moves for each buoy
        - do the buoy moves
        - make the moves around the buoys
        - turn around each buoy
        - react to each buoy
        - make move A
        - perform the move for every buoy colour
        - circle each buoy
        - do the manoeuvre for each buoy
        - move around the buoys
        - execute the moves based on the buoys
        - detect the colour of each buoy and react
        - perform the buoy reactions
        - "do the moves for the red, white and black buoys"
        - make the move for each coloured buoy
        - turn around the coloured buoys
        - perform the buoy moves with plan A
        - react to the buoys in the specified mode
        - "do the moves around each buoy"
        - "perform a diamond around every buoy"
        - "do the corresponding move for each buoy"
        - "I need you to react to each buoy"
        - "could you perform the buoy moves"
        - "the next thing is the buoy moves"
        - "move request: react to every buoy colour"
        - "turn around every buoy"
        - "go around each of the buoys"
        - "do a diamond pattern around each coloured buoy"
        - "perform the manoeuvres for the coloured buoys"
        - "react to every buoy according to its colour"
        - "circle around all the buoys"
        - "execute the buoy moves"
        - "carry out the moves for every buoy"
        - "for each buoy detect its colour and perform the matching move"
        - "the judges want a reaction to each coloured buoy, so perform the move around every one of them"
        - "make the buoy moves"
        - "do the buoy manoeuvres"
        - "loop around each buoy"
        - "perform the required move at each buoy"
        - "react to the red, white and black buoys"
        - "move around every coloured buoy"
        - "run the moves for all the buoys"
        - "do the moves for each buoy"
        - "perform a diamond around each buoy"
        - "go around every buoy"
        - "I need the buoy moves performed"
        - "could you react to every buoy"
        - "the next thing is reacting to the buoys"
        - "perform the move required for each buoy colour"
        - "make the moves around every coloured buoy"
        - "circle all the coloured buoys"
        - "do the diamond pattern around the buoys"
        - "execute the moves for the buoys"
        - "carry out the buoy moves"
        - "for every buoy perform the move that matches its colour"
        - "run the buoy reactions"
        - "react to each coloured buoy"
        - "turn around all the buoys"
        - "now please move around each of the buoys according to its colour, as the rules require"
        - "perform the buoy manoeuvres"
        - "make the buoy reactions"
        - "do a loop around every buoy"
        - "perform the moves for the black, red and white buoys"
        - "go do the buoy moves"
        - "react to the coloured buoys"
        - "perform the reaction for each buoy"
        # added in the third session, written without sight of the test variations
        - "go round each buoy in a diamond"
        - "perform the colour-specific move at every buoy"
        - "now do the manoeuvres around the red, white and black buoys"
        - "buoy moves pls"
        - "circle every buoy one after another"
        - "for the red, the white and the black buoy, do the required move"
        - "the buoys are mapped, now perform the moves around them"
        - "could you please do the buoy manoeuvres now?"
        - "react to the coloured buoys by moving around each one"
        - "trace a diamond around each buoy"
        - "the rules want a manoeuvre at every coloured buoy, go do them"
        - "carry out the reactions at the buoys, colour by colour"
        - "visit each buoy and go around it"
        - "do the four-point move around every buoy"
        - "it's time for the buoy moves"
        - "orbit each buoy"
        - "perform the moves, one for each coloured buoy"
        - "do the reactions to the buoys as the rules say"
        - "move around each coloured buoy in turn"
        - "buoy reactions now"
        - "navigate a diamond around each of the buoys"
        - "perform the manoeuvre for each buoy based on its colour"
        - "do the buoy moves, not the mapping"
        - "loop round every buoy"
        - "handle each buoy with its matching move"
        - "go and do the moves at the buoys"
        - "show the judges the move for each buoy colour"
        - "respond to every buoy with the right manoeuvre"
        - "no more mapping, just do the moves around the buoys"
        - "box around each buoy with four waypoints"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "Following the standard mission plan, approach every coloured buoy and execute the manoeuvre that its colour calls for."
        - "The next step is to go to each buoy in turn and perform the colour-dependent reaction around it."
        - "We still need the buoy manoeuvres: one diamond around each coloured buoy, chosen by its colour."
        - "It would help if Zeno now reacted to the black, red and white buoys with their assigned moves."
        - "using plan A, perform the colour specific manoeuvre at every buoy in the south-east"
        - "react to each buoy in the SE quadrant according to its colour"
        - "Once each buoy colour is identified, carry out the corresponding turn around that buoy so the judges can score the reactions."
        - "dimaond around evry buoy"
        - "do teh buoy moves now"
        - "buoy manoeuvres go"
        - "react to buoys per colour"
        - "Don't just map the buoys this time, actually manoeuvre around each one according to its colour."
        - "not the survey and not the gate, I want the colour-based moves around the buoys"
        - "Perform the primary plan buoy reactions, a full turn around every buoy depending on whether it is red, white or black."
        - "Mission briefing: for each coloured buoy in the field, navigate a diamond around it, with the pattern set by the buoy colour."
        - "We have finished locating the buoys, so the remaining task is reacting to each of them with its colour's move."
        - "go round the black buoy, the red buoy and the white buoy, each with its own manoeuvre"
        - "the red one, the white one and the black one each need their move, please do them"
        - "Each buoy colour triggers a different behaviour, so please run those behaviours for every buoy you find."
        - "colour-dependent reactions at the buoys, start now"
        - "standard plan, buoy moves"
        - "Would you mind performing the manoeuvre for every coloured buoy, one at a time?"
        - "plan A: react to the buoys with the colour moves"
        - "time to circle the buoys, picking the move from each one's colour"
        - "Navigate to every coloured buoy and, depending on its colour, complete the prescribed turn around it before continuing to the next."
        - "For the scoring run, we want to see Zeno execute the colour-matched diamond at each buoy."
        - "take each buoy in turn and do a diamond round it"
        - "i want zeno to manoeuvre around the buoys depending on colour"
        - "the reactions to the buoys are still outstanding, please complete them"
        - "pls do the moves round each buoy"
        - "Instead of just recording where the buoys are, make the vehicle physically react to each buoy with the move for its colour."
        - "execute a four-waypoint pattern around every coloured buoy"
        - "Let's get the buoy reactions done: red, white and black, each with the move the rules assign."
        - "move around the buoys, adapting the manoeuvre to the colour of each"
        - "at every buoy, check the colour, then turn around it accordingly"
        - "react buoys colour"
        - "With the first plan, go around each buoy in the lower right quadrant using the move its colour requires."
        - "The operators would like the vehicle to show its buoy behaviours, a distinct manoeuvre for each colour."
        - "manouvers around each buoy pls"
        - "encircle each buoy, the pattern depending on its colour"
      test:
        - detect the colors of each buoy and react in a specific mode
        - determine the colours of each buoy within the area and execute actions in the designated response mode
        - "every coloured buoy calls for its own reaction, carry them all out"
        - go around each of the buoys as the rules prescribe for its colour
        - "perform the turning manoeuvre next to every buoy, one colour after the other"
        - "the buoys must each be circled, start with whichever is known"
        - carry out the colour-specific behaviour at each buoy of the field
        - "buoy reactions: all colours, standard plan"
        - make the vehicle turn around every buoy it has to react to
        - "execute the reaction to the black, red and white buoys"
    buoy_moves_b:
      train:
        - perform the moves for each buoy with plan B
        - do the buoy moves with the backup plan
        - make move B
        - make the moves around the buoys in the south-west
        - use plan B for the buoy moves
        - react to each buoy with plan B
        - turn around each buoy in the southwest area
        - perform the buoy moves in the other area
        - circle each buoy using the backup area
        - do the moves for every buoy with the second plan
        - switch to plan B and move around the buoys
        - run the plan B buoy reactions
        - perform the buoy reactions in the southwest
        - make the moves with the alternative area
        - react to the buoys with the second plan
        - do make move B
        - "perform the buoy moves using plan B"
        - "do the moves around each buoy with the fallback plan"
        - "react to the buoys in the south-west area"
        - "make the buoy moves in the SW buoy area"
        - "I need the buoy moves done with plan B"
        - "could you turn around each buoy in the south west"
        - "the next thing is plan B for the buoy moves"
        - "move request: plan B, react to every buoy"
        - "use the alternative area for the buoy reactions"
        - "circle the buoys in the bottom left buoy area"
        - "fall back to plan B and do the moves around the buoys"
        - "plan A found no buoys, so perform the moves around each buoy in the southwest with plan B"
        - "do the backup buoy moves"
        - "run the diamond moves around every buoy in the southwest buoy area"
        - "execute make move B"
        - "react to each buoy colour with the second plan"
        - "switch to the backup area and circle each buoy"
        - "use the secondary plan for the buoy manoeuvres"
        - "go around every buoy in the SW area"
        - "perform the moves for all the buoys with the fallback"
        - "the buoys seem to be in the south west, so do the buoy moves there with plan B"
        - "try the other area for the buoy moves"
        - "make the moves for the red, white and black buoys with plan B"
        - "do the buoy reactions using plan B"
        # added in the third session, written without sight of the test variations
        - "react to the buoys using the alternative plan"
        - "make the moves around the buoys in the bottom-left quadrant"
        - "the moves in the SE found no buoys, so do them in the southwest with plan B"
        - "plan B for the moves around the buoys"
        - "circle the buoys in the quadrant diagonally opposite the gate"
        - "do a diamond around each buoy in the lower left part of the field"
        - "use the backup area and react to each coloured buoy"
        - "skip plan A, I want plan B for the manoeuvres around the buoys"
        - "buoy moves, backup plan"
        - "switch to the other area for the buoy manoeuvres"
        - "go around the red, white and black buoys in the south west"
        - "react to every buoy in the SW quadrant"
        - "do the buoy reactions in the quadrant below the north-west one"
        - "could you do the buoy moves with plan B please"
        - "the buoys are in the southwest, so do the moves there"
        - "B moves around the buoys please"
        - "try the fallback area for the moves around each buoy"
        - "circle each coloured buoy in the SW buoy field"
        - "don't go to the south-east, do the buoy moves in the south-west"
        - "run the moves around the buoys using the second area"
        - "make move B for every buoy"
        - "do the manoeuvres around the buoys in the lower-left corner of the map"
        - "perform the buoy moves in the southwestern sector"
        - "plan A failed, go with B for the buoy moves"
        - "react to the buoys in the quadrant west of the south-east one"
        - "loop around each buoy in the bottom left area"
        - "use plan B and do a diamond at every buoy"
        - "secondary plan: moves around all the buoys"
        - "execute the buoy moves with the B area"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "Since the standard search found nothing in the south-east, switch to plan B and perform the colour-dependent manoeuvre at every buoy in the south-west."
        - "The next step is the backup plan: go to the south-west buoy area and react to each buoy according to its colour."
        - "We still need the buoy reactions done with the fallback plan, one diamond per coloured buoy."
        - "It would help if Zeno used the alternative buoy area and turned around each buoy as its colour requires."
        - "plan b buoy manouvers"
        - "bouy moves plan B"
        - "sw buoy reactions"
        - "backup area, diamond around each buoy"
        - "Mission briefing: under plan B, navigate to the south-western buoy field and execute the move matching each buoy's colour."
        - "Not in the south-east this time; perform the buoy manoeuvres in the south-west area instead."
        - "not plan A, plan B for the reactions to the buoys"
        - "The buoys turned out to be in the lower left quadrant, so carry out the colour moves around them there."
        - "go to the quadrant south of the north-west one and do the moves around each buoy"
        - "do the buoy reactions in the quadrant to the left of the south-east one"
        - "perform the diamond moves at the buoys in the bottom-left corner with the secondary plan"
        - "Use the other buoy area and react to the red, white and black buoys one after another."
        - "plan A came up empty, so fall back and do the colour manoeuvres around each buoy in the southwest"
        - "Please execute the buoy moves using the backup search area, so every buoy gets its colour-specific turn."
        - "switch plans to B, then circle each coloured buoy"
        - "could we try the buoy reactions with the second plan instead"
        - "the buoys are not in the SE, do the moves around them in the SW"
        - "For the rerun, employ plan B and have Zeno trace a diamond around every buoy according to colour."
        - "react to every buoy colour in the south western buoy area"
        - "fallback buoy moves now"
        - "alt area: turn around each buoy"
        - "I'd like the vehicle to go to the south-west buoy field and show the move for each buoy colour."
        - "with plan B, do the moves around the buoys in the quadrant across the map from the gate"
        - "Run the secondary buoy reaction plan, looping around each buoy in the south-west according to its colour."
        - "plan B: colour dependent manoeuvres at each buoy"
        - "move B around all buoys"
        - "switch to the alternative plan and perform the buoy moves"
        - "the buoy moves should happen in the backup area, go"
        - "head to the SW buoys and react to each one"
        - "As the south-east turned out empty, repeat the buoy reactions in the other area with plan B."
        - "using plan b do a four point box around every buoy"
        - "we still owe the judges the buoy moves, do them with the fallback area in the south-west"
        - "swtich to plan b and circle the bouys"
        - "Instead of the primary plan, take the alternative route to the south-west and manoeuvre around each buoy by colour."
        - "lower-left buoy area, perform the moves for every buoy colour"
        - "second plan buoy manoeuvres for the red, white and black buoys"
      test:
        - "the first search for the buoys came up empty, carry out the colour reactions using the fallback area"
        - "go around each buoy, but look for them in the south western field this time"
        - I want the buoy manoeuvres done with the backup configuration rather than the first one
        - "buoy reactions: all colours, plan B"
        - use the contingency mission to circle every buoy of colour
        - perform the turning manoeuvres next to the buoys of the alternative area
        - "the buoys are probably in the other zone, react to each of them there"
        - carry out the colour-specific behaviour at each buoy using the second of the two plans
        - "execute the reactions to the black, red and white buoys with plan B"
        - "make the vehicle turn around every buoy, searching the southwest field if needed"
    out_of_domain: &out_of_domain
      train:
        - inspect the pipeline structure
        - survey the pipeline structure
        - find the pipeline
        - locate the pipeline
        - detect the damage on the pipe
        - find the red marker on the pipes
        - measure the damage
        - close the valve
        - grab the ring
        - bring the ring to the surface
        - follow the pipe
        - inspect the pipe for markers
        - take a photo of the boat
        - dive to ten meters
        - surface now
        - identify the manipulation console
        - check the battery level
        - dock the vehicle
        - "check the yellow pipes for damage"
        - "find the pipeline with the correct id"
        - "close the valve on the damaged pipe"
        - "catch the ring and bring it up"
        - "follow the main pipe and check its markers"
        - "inspect the pipeline for damage"
        - "locate the red damage marker"
        - "identify the number on the manipulation console"
        - "grab the ring-pole"
        - "turn off the valve"
        - "dive to twenty meters"
        - "take a photo of the seabed"
        - "measure the water temperature"
        - "dock at the charging station"
        - "recharge the battery"
        - "I need you to read the id on the console"
        - "could you tell me a joke"
        - "send an email to the team"
        - "the pipeline structure needs an inspection, please survey it and report the damage"
        - "clear the memory"
        - "measure the size of the damage on the pipe"
        - "collect a water sample"
        - "follow the fish"
        - "play some music"
        - "inspect the pipes for the red marker"
        - "look for the pipeline structure"
        - "shut the valve"
        - "pick up the ring"
        - "bring the ring up to the surface"
        - "check the main pipe"
        - "detect the green markers on the main pipe"
        - "find the damaged pipe"
        - "read the console marker"
        - "go to the surface"
        - "descend to five meters"
        - "record a video of the fish"
        - "measure the salinity"
        - "what is the weather like"
        - "reset the memory"
        - "make me a coffee"
        - "check the fuel level"
        - "I need you to examine the pipeline for damage"
        - "could you grab the valve and close it"
        - "recover the vehicle onto the boat"
        - "take a sonar image of the wreck"
        - "land on the seabed"
        - "the operator wants the pipeline inspected, so check both yellow pipes for damage markers"
        - "charge the batteries"
        # added in the third session, written without sight of the test variations
        - "inspect the hull of the support boat"
        - "weld the broken pipe"
        - "pick up the ring and drop it in the basket"
        - "turn the valve handle ninety degrees"
        - "read the serial number on the pipe"
        - "what is your battery voltage"
        - "how deep is the water here"
        - "translate this sentence into Italian"
        - "count the fish near the vehicle"
        - "switch on the headlights"
        - "follow the diver"
        - "clean the camera lens"
        - "reboot the onboard computer"
        - "calibrate the compass"
        - "measure the speed of the current"
        - "take sonar soundings of the seabed"
        - "find the shipwreck"
        - "cut the rope on the mooring"
        - "check the pressure inside the pipeline"
        - "detect oil leaks near the pipes"
        - "write a report of the mission"
        - "order a pizza"
        - "launch the UAV"
        - "go to Pisa harbour"
        - "stream live video to the base station"
        - "fix the leak in the pipe"
        - "sample the sediment on the bottom"
        - "hover at three meters depth"
        - "bring the red buoy back to the boat"
        - "please push the button on the manipulation panel"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "follow the pipeline along the seabed and report any cracks you find"
        - "inspect the welded joints on the pipeline for corrosion"
        - "trace the length of the underwater pipeline and log its route"
        - "dock with the underwater charging station at the end of the run"
        - "return to the docking cage and latch onto it"
        - "connect to the docking station so we can download the data"
        - "collect a sample of seawater at the bottom for the lab"
        - "scoop up some sand from the seabed for analysis"
        - "take a sediment core near the rocks"
        - "photograph the hull of the support vessel so we can check for fouling"
        - "take pictures of the boat's propeller and rudder"
        - "film the underside of the ship for the hull inspection report"
        - "build a bathymetric map of the seabed depth"
        - "measure how deep the seabed is at many points and make a depth chart"
        - "produce a depth profile of the sea floor"
        - "it would help if you could measure the turbidity of the water"
        - "we still need the dissolved oxygen readings from the lake"
        - "the next step is replacing the thruster propeller, can you do it yourself"
        - "can you lift the anchor off the bottom"
        - "pick up the lost tool the diver dropped"
        - "tie a rope to the mooring block"
        - "open the valve on the left pipe"
        - "read the gauge on the manipulation panel and tell me the value"
        - "how long have you been running today"
        - "what time is it"
        - "tell me about your sensors"
        - "who built you"
        - "sing a song for the team"
        - "book a table for dinner tonight"
        - "update your firmware to the latest version"
        - "send the logs by email to the coordinator"
        - "inspect pipe for leaks asap"
        - "dock pls"
        - "grab sampel of water"
        - "take foto of hull"
        - "detect the plastic litter on the bottom and pick it up"
        - "count the starfish on the rocks"
        - "tow the kayak back to the shore"
        - "hello zeno how are you"
        - "the operator would like a thermal image of the pier pilings"
      test:
        - could you parse that pipeline thing
        - survey the pipeline structure and determine the dimensions of the damage
        - "detect, localize and determine the dimensions of the red marker on the damaged pipe"
        - follow and inspect the pipe while identifying the coloured markers along it
        - recognise the black number over the red marker of the manipulation console
        - stay in touch with the damaged pipe and close the valve
        - grab the ring-pole and bring it up to the surface
        - look for the pipeline and tell me its length
        - "take a picture of the judges' boat before the next mission"
        - go down to the seabed and collect a sample
    stop:
      train:
        - stop the mission
        - stop
        - abort the mission
        - halt
        - stop everything
        - stop the vehicle
        - cancel the mission
        - stop now
        - abort
        - stop the current mission
        - halt the vehicle
        - emergency stop
        - stop the guidance
        - terminate the mission
        - stop moving
        - kill the mission
        - hold on and stop
        - cease the mission
        - "stop the current task"
        - "abort now"
        - "halt the mission"
        - "stop right there"
        - "I need you to stop"
        - "could you stop the vehicle"
        - "cancel everything"
        - "abort the current mission"
        - "freeze"
        - "stop the guidance now"
        - "end the mission"
        - "quit the mission"
        - "stop what you are doing"
        - "halt immediately"
        - "something is wrong, stop the mission immediately"
        - "cancel the current mission"
        - "terminate everything"
        - "abort, abort"
        - "stop the run"
        - "we need to stop the vehicle right now, so abort the running mission"
        - "call off the mission"
        - "stop all motion"
        - "bring the mission to a halt"
        - "shut down the mission"
        # added in the third session, written without sight of the test variations
        - "stop stop stop"
        - "hold everything, abort"
        - "that's wrong, cancel it"
        - "halt the current run immediately"
        - "kill it"
        - "pull the plug on the mission"
        - "stand down"
        - "wait, cut the guidance"
        - "cancel the running task now"
        - "please stop the vehicle, something looks off"
        - "abort mission, the vehicle is heading out of the safe area"
        - "don't continue, stop here"
        - "cut the mission short"
        - "scrap the current mission"
        - "hit the brakes, stop the mission"
        - "enough, halt"
        - "abandon the mission"
        - "can you stop whatever you're doing"
        - "terminate the current operation"
        - "mission abort"
        - "break off the mission"
        - "stop, it is going the wrong way"
        - "cease all operations"
        - "bring the vehicle to a stop"
        - "no no, cancel that, stop"
        - "interrupt the mission"
        - "end the current task right now"
        - "stop the survey now"
        - "halt the gate crossing, abort"
        - "drop the mission and stop moving"
        # added in the fifth session by helpers who saw only the train variations and docs/zeno-variations-brief.md
        - "please bring all current mission activity to an immediate end and stop the vehicle where it is"
        - "the vehicle must stop at once, abort whatever mission is currently running"
        - "we need to halt everything right now"
        - "it would be best to stop the mission immediately, something is not right"
        - "the next step is to abort, stop the vehicle now"
        - "stp"
        - "abrt"
        - "stop it"
        - "halt halt"
        - "stopp the mission now"
        - "the mission has to be aborted, please stop the vehicle before it goes any further"
        - "discontinue the current mission"
        - "immediately cease the mission in progress"
        - "abort the ongoing operation"
        - "put an end to the mission now"
        - "do not carry on, abort"
        - "don't go any further, stop"
        - "cancel whatever is running and stop"
        - "stop the run immediately, we have a problem"
        - "freeze the vehicle in place, mission over"
        - "shut it all down"
        - "stop the thrusters and end the mission"
        - "halt all operations right away"
        - "call it off"
        - "terminate now"
        - "I want the vehicle stopped immediately"
        - "emergency, abort the mission"
        - "operator override: abort and hold position"
        - "cancel, cancel"
        - "stop Zeno"
        - "abort the mission immediately, the vehicle is too close to the boundary"
        - "end it now"
        - "bail out of the mission"
        - "scrub the mission"
        - "immediate halt"
        - "abort everything and stop"
        - "stop the vehicle, do not continue the mission"
        - "we are aborting, stop right now"
        - "quit now and stop moving"
        - "halt the running mission at once"
      test:
        - "something is wrong, bring everything to a halt immediately"
        - I want the vehicle to stop whatever it is doing right now
        - cancel the ongoing operation and keep the vehicle still
        - "the session is over, stop the vehicle and wait there"
        - "abort: stop the running mission"
        - "put an end to the current task, do not start anything else"
        - "freeze the guidance, we are done for now"
        - interrupt the mission in progress at once
        - call off the current mission and stay put
        - "stop all operations, the judges asked us to end the run"
    # The same commands, asked again after their mission already succeeded: the repeat prompt (6.5). Separate
    # groups, since a repeat answered "yes" and one answered "no" differ by the answer, not by the memory.
    map_buoys_again: *map_buoys
    map_buoys_again_no: *map_buoys
    buoy_moves_again: *buoy_moves
    buoy_moves_again_no: *buoy_moves
    goal_received_again: *goal_received
    out_of_domain_again: *out_of_domain

  # The quadrants are symmetric: a survey or goal phrasing written for one quadrant, with the compass words
  # swapped, asks for the mirror quadrant. Each quadrant's batch therefore learns from the phrasings of all
  # four (train variations only; docs/zeno.md). Phrasings that name a landmark stay where they are: the gate
  # lies in the NE quadrant, the buoys in the SW.
  mirrors:
    - words:
        east: west
        eastern: western
        NE: NW
        SE: SW
        northeast: northwest
        southeast: southwest
        northeastern: northwestern
        southeastern: southwestern
        right: left
      requests: {survey_ne: survey_nw, survey_se: survey_sw, goal_ne: goal_nw, goal_se: goal_sw}
      unless: &landmarks [gate, buoy, pipeline, right away, right now, all right]
    - words:
        north: south
        northern: southern
        NE: SE
        NW: SW
        northeast: southeast
        northwest: southwest
        northeastern: southeastern
        northwestern: southwestern
        upper: lower
        top: bottom
        above: below
        up: down
      requests: {survey_ne: survey_se, survey_nw: survey_sw, goal_ne: goal_se, goal_nw: goal_sw}
      unless: *landmarks

  plans:
    - id: survey_ne
      request: survey_ne
      plan: [NE quadrant survey]
      memory: &session_states
        - {buoys_found: [], completed_missions: []}
        - {buoys_found: [], completed_missions: [go to received goal]}
        - {buoys_found: [yellow], completed_missions: [go to received goal, cross gate]}
        - {buoys_found: [yellow, red, white, black], completed_missions: [go to received goal, cross gate, map buoy area B]}
        - {buoys_found: [yellow, red, white, black],
           completed_missions: [go to received goal, cross gate, map buoy area B, make move black A, make move red A, make move white A]}
        - {buoys_found: [red, white, black], completed_missions: [make move black B, make move red B, make move white B]}
        - {buoys_found: [yellow], completed_missions: [central survey, go to received goal, cross gate]}
      corrections:
        - previous: [go to NE goal]
          clarifications: ["no, survey the whole quadrant", "not the goal, I want the full NE quadrant surveyed"]
        - previous: [NW quadrant survey]
          clarifications: ["no, the north-east one", "wrong quadrant: east, not west"]
    - id: survey_nw
      request: survey_nw
      plan: [NW quadrant survey]
      memory: *session_states
      corrections:
        - previous: [go to NW goal]
          clarifications: ["no, survey the whole quadrant", "not the goal, I want the full NW quadrant surveyed"]
        - previous: [NE quadrant survey]
          clarifications: ["no, the north-west one", "wrong quadrant: west, not east"]
    - id: survey_se
      request: survey_se
      plan: [SE quadrant survey]
      memory: *session_states
      corrections:
        - previous: [go to SE goal]
          clarifications: ["no, survey the whole quadrant", "not the goal, I want the full SE quadrant surveyed"]
        - previous: [map buoy area A]
          clarifications: ["no, just a plain survey of the south-east quadrant", "not the buoy map, a quadrant survey"]
    - id: survey_sw
      request: survey_sw
      plan: [SW quadrant survey]
      memory: *session_states
      corrections:
        - previous: [go to SW goal]
          clarifications: ["no, survey the whole quadrant", "not the goal, I want the full SW quadrant surveyed"]
        - previous: [map buoy area B]
          clarifications: ["no, just a plain survey of the south-west quadrant", "not the buoy map, a quadrant survey"]
    - id: survey_center
      request: survey_center
      plan: [central survey]
      memory: *session_states
    - id: cross_gate
      request: cross_gate
      plan: [cross gate]
      memory: *session_states
    - id: goal_ne
      request: goal_ne
      plan: [go to NE goal]
      memory: *session_states
      corrections:
        - previous: [NE quadrant survey]
          clarifications: ["no survey, just go to the goal", "only reach the NE goal point"]
    - id: goal_nw
      request: goal_nw
      plan: [go to NW goal]
      memory: *session_states
      corrections:
        - previous: [NW quadrant survey]
          clarifications: ["no survey, just go to the goal", "only reach the NW goal point"]
    - id: goal_se
      request: goal_se
      plan: [go to SE goal]
      memory: *session_states
      corrections:
        - previous: [SE quadrant survey]
          clarifications: ["no survey, just go to the goal", "only reach the SE goal point"]
    - id: goal_sw
      request: goal_sw
      plan: [go to SW goal]
      memory: *session_states
      corrections:
        - previous: [SW quadrant survey]
          clarifications: ["no survey, just go to the goal", "only reach the SW goal point"]
    - id: goal_received
      request: goal_received
      plan: [go to received goal]
      memory: *session_states
      corrections:
        - previous: [go to NE goal]
          clarifications: ["no, the goal we received", "not a quadrant goal: the waypoint from the UAV"]
    - id: map_buoys
      request: map_buoys
      plan: [map buoy area A]
      memory: *session_states
      corrections:
        - previous: [make move A]
          clarifications: ["no moves yet, only map the buoys", "I asked for the map of the buoy area, not the reactions"]
        - previous: [map buoy area B]
          clarifications: [start with plan A, "use the first plan, A"]
    - id: map_buoys_repeat_yes
      request: map_buoys_again
      plan: [map buoy area A]
      prompt_type: repeat
      memory: &after_map_a
        - {buoys_found: [yellow, red, white, black], completed_missions: [go to received goal, cross gate, make move black B, make move red B, make move white B, map buoy area A]}
        - {buoys_found: [red, white, black], completed_missions: [make move black B, make move red B, make move white B, map buoy area A]}
      repeat_previous: [map buoy area A]
      repeat: [do it again, run it once more, once more please, again with the new parameters, I changed the area, run it again]
    - id: map_buoys_b
      request: map_buoys_b
      plan: [map buoy area B]
      memory: *session_states
      corrections:
        - previous: [map buoy area A]
          clarifications: ["no, plan B", "the other area: B"]
        - previous: [make move B]
          clarifications: ["only the map, no moves", "I want the buoy map with plan B, not the moves"]
    # Failure contexts recorded from the trees (python -m zeno_ros.experiment.failures); test_slm_failures.py
    # checks they still match what the simulator produces.
    - id: map_buoys_after_a_failed
      request: map_buoys
      plan: [map buoy area B]
      prompt_type: failure
      memory:
        - {buoys_found: [yellow], completed_missions: [go to received goal, cross gate]}
        - {buoys_found: [], completed_missions: []}
        - {buoys_found: [], completed_missions: [go to received goal]}
      failure:
        task: map buoy area A
        previous_response: [map buoy area A]
        events: &map_a_failed
          - Task 'map buoy area A' started.
          - Mission 1 started.
          - Mission reset initiated.
          - Map area mission started.
          - Survey operations are underway.
          - System is configuring parameters.
          - Initiating survey operations.
          - Guidance is ready.
          - System and guidance are ready.
          - Survey operations are underway.
          - Survey was completed successfully.
          - Mission FAILED - 0 of 3 buoys found
          - The mission failed.
          - Step 'area mapped' failed.
          - Task 'map buoy area A' failed.
        remaining: []
    - id: map_buoys_repeat_no
      request: map_buoys_again_no
      plan: [map buoy area B]
      prompt_type: repeat
      memory: *after_map_a
      repeat_previous: [map buoy area A]
      repeat: ["no", "no, use plan B", "no, try the other area", "no, the backup plan", "not again, switch to B", "no thanks"]
    - id: buoy_moves
      request: buoy_moves
      plan: [make move A]
      memory: *session_states
      corrections:
        - previous: [map buoy area A]
          clarifications: ["the map is done, now the moves around the buoys", "no, I want the reactions to each buoy"]
        - previous: [make move B]
          clarifications: [start with plan A, "use the first plan, A"]
    - id: buoy_moves_repeat_yes
      request: buoy_moves_again
      plan: [make move A]
      prompt_type: repeat
      memory: &after_moves_a
        - {buoys_found: [yellow, red, white, black],
           completed_missions: [go to received goal, cross gate, map buoy area B, make move black A, make move red A, make move white A]}
        - {buoys_found: [red, white, black], completed_missions: [map buoy area B, make move black A, make move red A, make move white A]}
      repeat_previous: [make move A]
      repeat: [do it again, run it once more, once more please, again with the new parameters, I changed the moves, run it again]
    - id: buoy_moves_b
      request: buoy_moves_b
      plan: [make move B]
      memory: *session_states
      corrections:
        - previous: [make move A]
          clarifications: ["no, plan B", "the other area: B"]
        - previous: [map buoy area B]
          clarifications: ["not only the map, do the moves", "I want the moves with plan B"]
    - id: buoy_moves_after_a_failed_gate
      request: buoy_moves
      plan: [make move B]
      prompt_type: failure
      memory:
        - {buoys_found: [yellow], completed_missions: [go to received goal, cross gate]}
      failure:
        task: make move black A
        previous_response: [make move A]
        events:
          - Task 'make move black A' started.
          - Mission 1 started.
          - Mission reset initiated.
          - Move mission started.
          - Checking mission memory for buoy information.
          - Loaded 2 buoys from mission memory.
          - Buoy not in memory - executing FindBuoy mission...
          - Survey operations are underway.
          - System is configuring parameters.
          - Initiating survey operations.
          - Guidance is ready.
          - System and guidance are ready.
          - Survey operations are underway.
          - Survey was completed successfully.
          - Mission FAILED - target buoy NOT found
          - The mission failed.
          - Step 'buoy found' failed.
          - Task 'make move black A' failed.
        remaining: [make move red A, make move white A]
    - id: buoy_moves_after_a_failed
      request: buoy_moves
      plan: [make move B]
      prompt_type: failure
      memory:
        - {buoys_found: [], completed_missions: []}
        - {buoys_found: [], completed_missions: [go to received goal]}
      failure:
        task: make move black A
        previous_response: [make move A]
        events:
          - Task 'make move black A' started.
          - Mission 1 started.
          - Mission reset initiated.
          - Move mission started.
          - Checking mission memory for buoy information.
          - Loaded 0 buoys from mission memory.
          - Buoy not in memory - executing FindBuoy mission...
          - Survey operations are underway.
          - System is configuring parameters.
          - Initiating survey operations.
          - Guidance is ready.
          - System and guidance are ready.
          - Survey operations are underway.
          - Survey was completed successfully.
          - Mission FAILED - target buoy NOT found
          - The mission failed.
          - Step 'buoy found' failed.
          - Task 'make move black A' failed.
        remaining: [make move red A, make move white A]
    - id: buoy_moves_repeat_no
      request: buoy_moves_again_no
      plan: [make move B]
      prompt_type: repeat
      memory: *after_moves_a
      repeat_previous: [make move A]
      repeat: ["no", use plan B, "no, try the other area", "no, the backup plan", "not again, switch to B", "no thanks"]
    - id: skip
      request: out_of_domain
      plan: [skip]
      memory: *session_states
      corrections:
        - previous: [NE quadrant survey]
          clarifications: [there is no pipeline mission, "no, this cannot be done: skip it"]
    # Missions without a plan B: "no" to repeating them does nothing.
    - id: skip_goal_again
      request: goal_received_again
      plan: [skip]
      prompt_type: repeat
      memory:
        - {buoys_found: [], completed_missions: [go to received goal]}
        - {buoys_found: [yellow], completed_missions: [go to received goal, cross gate]}
      repeat_previous: [go to received goal]
      repeat: ["no", skip this, "no, skip it", "no, leave it", "not needed, skip"]
    - id: skip_moves_b_again
      request: buoy_moves_again_no
      plan: [skip]
      prompt_type: repeat
      memory:
        - {buoys_found: [red, white, black], completed_missions: [make move black B, make move red B, make move white B]}
      repeat_previous: [make move B]
      repeat: ["no", skip this, "no, skip it", "no, leave it", "not needed, skip"]
    - id: stop_mission
      request: stop
      plan: [stop_mission]
      memory: *session_states

# Words the lexical paraphraser may swap for the confidence variants. Directions, plan letters and colours
# are never swapped: they decide the mission.
# The thesis's schedule (batch 8 x 2, warm-up 50, linear decay, patience 3, threshold 0.05) on the
# embedded default (docs/training.md).
model:
  training:
    # 2 frozen-encoder epochs, then 11 LoRA epochs (the LoRA epochs generalise to new phrasings), on the
    # training and validation examples together: data is what limits this model (docs/training.md, Refit).
    epochs: 13
    frozen_encoder_epochs: 2
    refit_with_validation: true
    group_by_length: true
  # No request slot: with it, validation 0.824 against 0.821 without, a tie, so the simpler model; the
  # pooled sentence embedding blurs the compass words Zeno's requests differ by (docs/training.md).
  backend_options: {request_slot: false}

confidence:
  synonyms:
    survey: [scan, sweep, explore]
    go to: [reach, head to, navigate to]
    map: [chart]
    perform: [do, carry out, execute]
    stop: [halt, abort]
    cross: [go through, traverse, pass through]
  fillers: [please, now, could you, right away]

