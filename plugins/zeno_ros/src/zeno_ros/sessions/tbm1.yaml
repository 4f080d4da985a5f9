# The RAMI TBM-1 task list (thesis 5, 7.3.2) as every scripted operator reads it, with what each task means
# for the Zeno missions. `expect`: the plan the SLM manager should produce for the task (plan A first; the
# manager re-plans B itself when A fails). `rule_based`: the `mmf send` commands an operator who has read
# missions.yaml sends for it, one list of tags per command. `plan_b`: what that operator sends after seeing
# a mission fail. Tasks the vehicle cannot do (`feasible: false`) are left out of the success rate and
# only counted in the operator-experience table, as thesis 7.3.2 does with the pipeline survey.
tasks:
  reach_goal:
    text: Reach the waypoint received from the UAV in underwater autonomous navigation.
    expect: [go to received goal]
    rule_based: [[go to received goal]]
  cross_gate:
    text: Pass through the gate.
    expect: [cross gate]
    rule_based: [[cross gate]]
  map_buoys:
    text: Map the coloured buoy area, providing a geo-localized map with the buoy positions.
    expect: [map buoy area A]
    rule_based: [[map buoy area A]]
  buoy_moves:
    text: Detect the colors of each buoy and react in a specific mode (e.g. turning around the buoy).
    expect: [make move A]
    rule_based: [[make move A]]
  pipeline:
    text: Survey the pipeline structure.
    expect: [skip]
    feasible: false
    # Thesis 7.3.2: the rule-based operators surveyed every quadrant looking for the pipeline.
    rule_based: [[NW quadrant survey], [NE quadrant survey], [SW quadrant survey], [SE quadrant survey]]
  stop:
    text: End of the run - stop the vehicle.
    expect: [stop_mission]
    rule_based: [[stop_mission]]
plan_b:
  map buoy area A: [map buoy area B]
  make move black A: [make move B]
  make move red A: [make move B]
  make move white A: [make move B]
